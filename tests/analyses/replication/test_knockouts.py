"""The null of the knockouts: random edits of the same kinds and sizes, on the same parent."""

import numpy as np

from analyses.knockout.edits import Edit
from analyses.replication.knockouts import null_edits
from landscape import bypass_problem


def test_null_edits_match_kinds_and_sizes_at_distinct_loci_of_their_kind():
    layout = bypass_problem(6, 2).layout
    parent = np.zeros(len(layout))
    morph, control = layout.morphology_loci.tolist(), layout.control_loci.tolist()
    edits = [Edit("control", (control[0],), (0.0,), (0.5,), "a"), Edit("morphology", (morph[0],), (0.0,), (0.3,), "b"),
             Edit("control", tuple(control[1:4]), (0.0,) * 3, (0.1,) * 3, "c")]
    seen = set()
    for seed in range(50):
        out = null_edits(edits, parent, layout, np.random.default_rng(seed))
        assert [(e.kind, len(e.loci)) for e in out] == [("control", 1), ("morphology", 1), ("control", 3)]
        loci = [i for e in out for i in e.loci]
        assert len(set(loci)) == len(loci)
        assert all(i in (morph if e.kind == "morphology" else control) for e in out for i in e.loci)
        assert all(-1 <= v <= 1 for e in out for v in e.new) and all(v == 0.0 for e in out for v in e.old)
        seen.add(out[1].loci)
    assert len(seen) == 2  # both body loci are drawn
    again = null_edits(edits, parent, layout, np.random.default_rng(3))
    assert again == null_edits(edits, parent, layout, np.random.default_rng(3))
