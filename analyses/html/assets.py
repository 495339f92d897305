"""The page's style sheet and its one script (sortable tables, figures full size on a click), inlined in every page.

No font, script or style is fetched: the page's Content-Security-Policy allows nothing but its own
inline style and script and ``data:`` images, so a page that tried to load anything would say so
in the browser's console (the browser test reads it).
"""

CSP = "default-src 'none'; img-src data:; style-src 'unsafe-inline'; script-src 'unsafe-inline'"
"""What the page may load: its inline style and script, and images from data URIs; nothing from a network."""

STYLE = """
:root { --ink: #1f2328; --muted: #59636e; --line: #d1d9e0; --soft: #f6f8fa; --accent: #0b5cad; --warn: #9a3412; }
* { box-sizing: border-box; }
body { margin: 0; color: var(--ink); font: 15px/1.55 system-ui, -apple-system, "Segoe UI", Roboto, sans-serif; }
main { max-width: 1180px; margin: 0 auto; padding: 24px 28px 64px; }
h1, h2, h3, h4, h5, h6 { line-height: 1.25; margin: 1.6em 0 0.5em; }
h1 { font-size: 1.8em; margin-top: 0.4em; } h2 { font-size: 1.4em; border-bottom: 1px solid var(--line);
  padding-bottom: 0.25em; } h3 { font-size: 1.15em; } h4, h5, h6 { font-size: 1em; }
article.study, article.index { border-top: 3px solid var(--line); margin-top: 2.5em; padding-top: 0.5em; }
main > article:first-child { border-top: none; margin-top: 0; }
a { color: var(--accent); }
code { font: 0.9em ui-monospace, SFMono-Regular, Menlo, Consolas, monospace; background: var(--soft);
  padding: 0.1em 0.3em; border-radius: 4px; }
pre { background: var(--soft); border: 1px solid var(--line); border-radius: 6px; padding: 10px 12px;
  overflow-x: auto; white-space: pre-wrap; word-break: break-word; }
pre code { background: none; padding: 0; }
.source, .muted { color: var(--muted); }
.physics { background: #eef6ff; border-left: 4px solid var(--accent); padding: 6px 10px; }
.physics.unknown { background: #fff4ed; border-left-color: var(--warn); }
nav.toc { background: var(--soft); border: 1px solid var(--line); border-radius: 6px; padding: 6px 14px;
  margin: 1em 0; } nav.toc ul { margin: 0.3em 0; padding-left: 1.2em; }
div.table { overflow-x: auto; margin: 0.8em 0; }
table { border-collapse: collapse; font-size: 0.92em; }
p.caption { font-weight: 600; margin: 0 0 4px; }
table.studies td:first-child { min-width: 15em; } table.studies td:nth-child(2) { min-width: 22em; }
th, td { border: 1px solid var(--line); padding: 4px 8px; text-align: left; vertical-align: top; }
thead th { background: var(--soft); position: sticky; top: 0; }
tbody tr:nth-child(even) { background: #fbfcfd; }
table.sortable thead th { cursor: pointer; user-select: none; white-space: nowrap; }
table.sortable thead th::after { content: " \\2195"; color: var(--muted); font-size: 0.85em; }
table.sortable thead th[aria-sort=ascending]::after { content: " \\25B2"; color: var(--ink); }
table.sortable thead th[aria-sort=descending]::after { content: " \\25BC"; color: var(--ink); }
figure { margin: 1em 0; overflow-x: auto; }
figure img { max-width: 100%; height: auto; border: 1px solid var(--line); cursor: zoom-in; }
figure img.full { max-width: none; cursor: zoom-out; }
figcaption { color: var(--muted); font-size: 0.9em; }
.warning { color: var(--warn); font-weight: 600; }
.verdict { border: 1px solid var(--line); border-left: 4px solid var(--accent); border-radius: 6px;
  padding: 8px 12px; margin: 0.8em 0; } .verdict .outcome { font-weight: 700; }
.verdict dl { display: grid; grid-template-columns: max-content 1fr; gap: 2px 12px; margin: 0.4em 0 0; }
.verdict dt { color: var(--muted); }
.fact { margin-left: 0.5em; }
ul.absent li { color: var(--warn); } ul.absent li span { color: var(--ink); }
details { margin: 0.2em 0; } summary { cursor: pointer; } div.file p { margin: 0.2em 0; }
footer { color: var(--muted); font-size: 0.85em; border-top: 1px solid var(--line); margin-top: 3em;
  padding-top: 0.5em; }
"""

SCRIPT = """
(function () {
  "use strict";
  function key(cell) {
    var text = cell ? cell.textContent.trim() : "";
    var m = text.replace(/,/g, "").match(/^[+-]?(\\d+\\.?\\d*|\\.\\d+)(e[+-]?\\d+)?/i);
    return m ? {num: parseFloat(m[0]), text: text} : {num: null, text: text.toLowerCase()};
  }
  function compare(a, b) {
    if (a.num !== null && b.num !== null) { return a.num - b.num; }
    if (a.num !== null) { return -1; }
    if (b.num !== null) { return 1; }
    return a.text < b.text ? -1 : (a.text > b.text ? 1 : 0);
  }
  function sortBy(table, heads, th, col) {
    var ascending = th.getAttribute("aria-sort") !== "ascending";
    Array.prototype.forEach.call(heads, function (h) { h.setAttribute("aria-sort", "none"); });
    th.setAttribute("aria-sort", ascending ? "ascending" : "descending");
    var body = table.tBodies[0];
    var rows = Array.prototype.map.call(body.rows, function (row, i) {
      return {row: row, key: key(row.cells[col]), i: i};
    });
    rows.sort(function (a, b) { return (ascending ? 1 : -1) * compare(a.key, b.key) || a.i - b.i; });
    rows.forEach(function (r) { body.appendChild(r.row); });
  }
  document.querySelectorAll("table.sortable").forEach(function (table) {
    if (!table.tHead || !table.tBodies.length) { return; }
    var heads = table.tHead.rows[0].cells;
    Array.prototype.forEach.call(heads, function (th, col) {
      th.tabIndex = 0;
      th.title = "sort by this column";
      th.setAttribute("aria-sort", "none");
      th.addEventListener("click", function () { sortBy(table, heads, th, col); });
      th.addEventListener("keydown", function (e) {
        if (e.key === "Enter" || e.key === " ") { e.preventDefault(); sortBy(table, heads, th, col); }
      });
    });
  });
  document.querySelectorAll("figure img").forEach(function (img) {
    img.title = "click for full size";
    img.addEventListener("click", function () { img.classList.toggle("full"); });
  });
}());
"""
