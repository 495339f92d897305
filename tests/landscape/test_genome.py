import numpy as np
import pytest
from hypothesis import given
from hypothesis import strategies as st

from landscape.biped.config import SimConfig
from landscape.biped.problem import RUN_SETS, biped_layout
from landscape.genome import GenomeLayout, Locus


def test_paper_genome_lengths_and_morphology_positions():
    cfg = SimConfig()
    lengths = {n: len(biped_layout(rs, cfg)) for n, rs in RUN_SETS.items()}
    assert lengths == {1: 60, 2: 63, 3: 60, 4: 68}
    assert biped_layout(RUN_SETS[2], cfg).morphology_loci.tolist() == [10, 31, 52]
    assert biped_layout(RUN_SETS[4], cfg).morphology_loci.tolist() == [4, 12, 21, 29, 38, 46, 55, 63]
    assert biped_layout(RUN_SETS[1], cfg).morphology_loci.size == 0


def test_morphology_loci_are_spread_evenly():
    layout = biped_layout(RUN_SETS[4], SimConfig())
    gaps = np.diff(layout.morphology_loci)
    assert gaps.min() >= 8 and gaps.max() <= 9


def test_control_and_morphology_partition_the_genome():
    layout = biped_layout(RUN_SETS[2], SimConfig())
    both = np.sort(np.concatenate([layout.control_loci, layout.morphology_loci]))
    assert both.tolist() == list(range(63))
    assert [layout.loci[i].name for i in layout.morphology_loci] == [
        "lower_leg_radius", "upper_leg_radius", "waist_radius"]
    # control loci keep the controller's weight order
    assert layout.loci[layout.control_loci[0]].name == "T1->H1"
    assert layout.loci[layout.control_loci[-1]].name == "B2->M6"


def test_decode_maps_ends_and_midpoint():
    layout = biped_layout(RUN_SETS[2], SimConfig(weight_scale=4.0))
    g = np.zeros(63)
    g[10], g[31], g[52] = -1.0, 1.0, 0.0
    g[layout.control_loci[0]] = 1.0
    weights, body = layout.decode(layout.validate(g))
    assert weights[0] == 4.0 and weights[1] == 0.0
    assert body == {"lower_leg_radius": 0.2, "upper_leg_radius": 0.8, "waist_radius": 0.5}


@given(st.floats(-1, 1), st.floats(-10, 10), st.floats(0.01, 10))
def test_locus_encode_inverts_decode(gene, low, width):
    locus = Locus("x", "control", low, low + width)
    assert locus.encode(locus.decode(gene)) == pytest.approx(gene, abs=1e-9)


@pytest.mark.parametrize(
    ("genome", "fragment"),
    [
        (np.zeros(59), "has 59 genes; this layout expects 60"),
        (np.zeros(61), "has 61 genes"),
        (np.full(60, np.nan), "non-finite"),
        (np.r_[np.zeros(59), np.inf], "non-finite"),
        (np.r_[np.zeros(59), 1.0001], "must lie in [-1, 1]"),
        (np.r_[-1.5, np.zeros(59)], "must lie in [-1, 1]"),
        (np.zeros((6, 10)), "flat sequence"),
        (["a"] * 60, "not a sequence of numbers"),
    ],
)
def test_validate_refuses_bad_genomes(genome, fragment):
    layout = biped_layout(RUN_SETS[1], SimConfig())
    with pytest.raises(ValueError, match=None) as err:
        layout.validate(genome)
    assert fragment in str(err.value)


def test_validate_returns_read_only_copy():
    layout = biped_layout(RUN_SETS[1], SimConfig())
    src = np.zeros(60)
    g = layout.validate(src)
    src[0] = 0.5
    assert g[0] == 0.0 and not g.flags.writeable


def test_layout_refuses_duplicate_names_and_bad_ranges():
    with pytest.raises(ValueError, match="unique"):
        GenomeLayout((Locus("a", "control", 0, 1), Locus("a", "control", 0, 1)))
    with pytest.raises(ValueError, match="low < high"):
        GenomeLayout((Locus("a", "control", 1, 1),))
    with pytest.raises(ValueError, match="kind"):
        GenomeLayout((Locus("a", "brain", 0, 1),))  # type: ignore[arg-type]


def test_a_fixed_body_genome_embeds_in_the_variable_body_layout_as_the_same_biped():
    from landscape.biped.problem import make_problem

    fixed, free = make_problem(1, SimConfig(max_steps=150)), make_problem(2, SimConfig(max_steps=150))
    g = fixed.layout.random(np.random.default_rng(4))
    full = free.layout.embed(g, fixed.layout)
    assert full[free.layout.morphology_loci].tolist() == [0.0, 0.0, 0.0]
    assert free.evaluate(full).fitness == fixed.evaluate(g).fitness
    with pytest.raises(ValueError, match="not in this layout"):
        fixed.layout.embed(full, free.layout)
