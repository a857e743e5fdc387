"""Which catalogue categories each suite may use, and the held-out pair.

The stress suite mirrors the paper's UF850 set (appendix A): five produce categories that
appear as duplicate pairs (banana, carrot, bell pepper, lemon, eggplant), five singletons,
and bowls, plates, cups and containers. The procedural suite uses 20 catalogue categories.
The two **held-out categories** (``corn``, ``peach``) are never used by any other suite or
by the tests; only the held-out sequential split uses them, and only as targets.
"""

from __future__ import annotations

from .generate import Pools

#: Evaluation-only categories (paper Table III, "held-out categories (2)").
HELD_OUT = ("corn", "peach")

UF850_DUPLICATES = ("banana", "carrot", "bell_pepper", "lemon", "eggplant")
UF850_SINGLES = ("apple", "orange", "potato", "tomato", "cucumber")
UF850_TABLEWARE = ("bowl", "plate", "cup", "container")

#: The procedural suite's 20 categories (the catalogue minus the held-out pair).
PROCEDURAL = ("banana", "carrot", "bell_pepper", "lemon", "lime", "eggplant", "apple", "orange", "potato",
              "tomato", "cucumber", "onion", "mushroom", "bowl", "plate", "cup", "mug", "container", "can",
              "sponge")

#: Categories with more than one colour in the catalogue (attribute templates).
MULTICOLOR = ("bell_pepper", "apple", "onion", "mushroom", "cup", "mug", "can", "sponge")

GRASPABLE_TABLEWARE = ("cup", "mug", "can", "sponge")
PRODUCE = ("banana", "carrot", "bell_pepper", "lemon", "lime", "eggplant", "apple", "orange", "potato",
           "tomato", "cucumber", "onion", "mushroom")

STRESS = Pools(
    targets=UF850_DUPLICATES + UF850_SINGLES,
    anchors=UF850_TABLEWARE + UF850_SINGLES,
    containers=("bowl", "container"),
    supports=("plate",),
    multicolor=("bell_pepper", "apple"),
    fill=UF850_DUPLICATES + UF850_SINGLES + UF850_TABLEWARE,
)
#: Stress settings with duplicates draw them from the UF850 duplicate pairs.
STRESS_DUPLICATES = Pools(
    targets=UF850_DUPLICATES, anchors=STRESS.anchors, containers=STRESS.containers,
    supports=STRESS.supports, multicolor=STRESS.multicolor, fill=STRESS.fill)

PROCEDURAL_POOLS = Pools(
    targets=PRODUCE + GRASPABLE_TABLEWARE,
    anchors=PROCEDURAL,
    containers=("bowl", "container"),
    supports=("plate",),
    multicolor=MULTICOLOR,
    fill=PROCEDURAL,
)


def held_out_pools() -> Pools:
    """Targets only from the held-out pair; everything else as in the procedural suite."""
    return Pools(targets=HELD_OUT, anchors=PROCEDURAL_POOLS.anchors, containers=PROCEDURAL_POOLS.containers,
                 supports=PROCEDURAL_POOLS.supports, multicolor=(), fill=PROCEDURAL_POOLS.fill)


def check_disjoint() -> None:
    """Raise if a held-out category leaked into another suite's pools."""
    for name, pools in (("stress", STRESS), ("procedural", PROCEDURAL_POOLS)):
        for field in ("targets", "anchors", "containers", "supports", "multicolor", "fill"):
            leak = set(getattr(pools, field)) & set(HELD_OUT)
            if leak:
                raise AssertionError(f"{name}.{field} uses held-out categories {sorted(leak)}")
