"""The study file of the small synthetic studies the report tests evolve: its head, then the sets given."""


def small_study(sets: str, *, population: int = 10, generations: int = 6) -> str:
    """A study named ``small`` (archives in ``archive``, stores in ``work``) of ``sets`` (TOML ``[sets.X]`` tables)."""
    return (f'[study]\nname = "small"\narchive = "archive"\nwork = "work"\n[protocol]\npopulation = {population}\n'
            f"generations = {generations}\n{sets.strip()}\n")
