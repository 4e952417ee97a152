"""Symbol spaces: the DCG space really is every subset x every type; ADCG builds the true ones."""

import itertools

from grounders.adcg.symbols import (
    CONTAINER_TYPES,
    Geometry,
    adcg_containers,
    dcg_space_size,
    dcg_subsets,
    recorded_containers,
)
from world.generate import generate


def test_dcg_space_is_every_subset_of_two_or_more():
    ids = [3, 5, 8, 9, 11]
    subsets = list(dcg_subsets(ids))
    expected = [c for k in range(2, 6) for c in itertools.combinations(ids, k)]
    assert subsets == expected and len(subsets) == 2 ** 5 - 5 - 1
    assert dcg_space_size(5) == len(CONTAINER_TYPES) * len(subsets)
    assert dcg_space_size(12) == 4 * 4083


def test_adcg_space_holds_the_recorded_structures_and_is_small():
    for seed in range(6):
        scene = generate("mixed", seed, 12)
        geo = Geometry(scene)
        found = {c.key() for c in adcg_containers(geo.ids, geo)}
        assert {c.key() for c in recorded_containers(scene)} <= found
        assert len(found) < dcg_space_size(12) / 100


def test_members_follow_each_type_order(structures):
    geo = Geometry(structures)
    found = {str(c) for c in adcg_containers(geo.ids, geo)}
    assert {"row(1,2,3)", "column(6,5,4)", "tower(7,8,9)"} <= found
