"""Heldout3 split (session 4, untouched), part D: more positional, negation, coordination
and distractor items across the new voices (weighting towards the classes that cause
identity switches). Conventions as in items_heldout3_a.py's docstring."""
# flake8: noqa
from build import I, sec
from kit import *

H = "heldout3"

sec(H, "ordinal", "museum")
I("Lift the third figurine from the left, please.", pick(O("figurine"), af=[("leftmost", 3)]),
  scene=S(*row("figurine", 5, dy=-0.12), cam=False), out=["figurine_3"], note="robot only; third of five from +y")
I("Take the second coin from my right.", pick(O("coin"), af=[("rightmost", 2)], cue="user"),
  scene=S(*row("coin", 4, size=(0.03, 0.03, 0.005)), user=True), out=["coin_2"],
  note="user across the table: their right = +y, so from their right 1, 2")
sec(H, "ordinal", "recipe")
I("next up, grab the second egg from the left", pick(O("egg"), af=[("leftmost", 2)]),
  scene=S(*row("egg", 4, dy=-0.1, size=(0.05, 0.04, 0.06))), out=["defer"],
  note="camera across, no cue: robot egg_2, camera egg_3")
I("now take the last ramekin on the left", pick(O("ramekin"), af=["leftmost"]),
  scene=S(*row("ramekin", 3), cam=False), out=["ramekin_1"],
  note="'the last ... on the left' = leftmost, robot frame only")
sec(H, "ordinal", "toddler-parent")
I("get the second block from the bottom of the tower", pick(O("block"), un=["second", "bottom of the tower"]),
  scene=S(o("block_1", 0.5, 0.0, z=0.025), o("block_2", 0.5, 0.0, z=0.075), o("block_3", 0.5, 0.0, z=0.125)),
  out=["defer"], note="a vertical rank in a stack has no slot: reported")

sec(H, "superlative", "retail-shelf")
I("pull the can closest to the front", pick(O("can"), af=["frontmost"]),
  scene=S(*col("can", 3), cam=False), out=["can_1"], note="front = nearer the robot, robot frame only")
I("grab the largest jar on the shelf", pick(O("jar"), on(O("shelf")), af=["largest"]),
  note="a size superlative restricted by the support")
sec(H, "superlative", "surgeon-assistant")
I("Smallest clamp.", pick(O("clamp"), af=["smallest"]),
  scene=S(o("clamp_1", 0.45, 0.15, size=(0.15, 0.05, 0.02)), o("clamp_2", 0.45, -0.15, size=(0.09, 0.03, 0.015))),
  out=["clamp_2"], note="bare instrument call with a size superlative")
sec(H, "superlative", "craft-table")
I("pass me the scissors farthest from you", pick(O("scissors"), af=["backmost"], cue="robot"),
  scene=S(*col("scissors", 3, dx=0.15)), out=["scissors_3"], note="farthest from you = backmost + robot cue")

sec(H, "middle", "gardener")
I("grab the middle trowel of the three", pick(O("trowel"), af=["middle"]),
  scene=S(*row("trowel", 3, size=(0.25, 0.06, 0.03))), out=["trowel_2"], note="the middle of a row of three")
sec(H, "middle", "game-stream")
I("bro take the orb in the middle", pick(O("orb"), af=["middle"]),
  scene=S(o("orb_1", 0.45, 0.25), o("orb_2", 0.45, 0.0), o("orb_3", 0.45, -0.25), o("orb_4", 0.65, 0.0)),
  out=["defer"], note="along y (the wider spread) orb_2 and orb_4 share the middle position: no single middle one")

sec(H, "negation", "retail-shelf")
I("take the bottle that isn't on the shelf", pick(O("bottle"), on(O("shelf"), neg=True)),
  scene=S(o("shelf_1", 0.6, 0.2, size=(0.3, 0.2, 0.03), receptacle=True), o("bottle_1", 0.6, 0.2, z=0.14),
          o("bottle_2", 0.45, -0.2)), out=["bottle_2"], note="bottle_1 stands on the shelf")
sec(H, "negation", "surgeon-assistant")
I("Clamp, not the small one.", pick(O("clamp", ex=[X(s="small")])),
  scene=S(o("clamp_1", 0.45, 0.15, size_attr="small"), o("clamp_2", 0.45, -0.15, size_attr="large")),
  out=["clamp_2"], note="the small one is excluded")
sec(H, "negation", "recipe")
I("grab the knife, not the bread knife", pick(O("knife", ex=[O("bread knife")])),
  scene=S(o("knife_1", 0.45, 0.15), o("bread-knife_1", 0.45, -0.15, size=(0.3, 0.03, 0.02))), out=["knife_1"],
  note="the bread knife is excluded by its full name")

sec(H, "exclusion", "recipe")
I("pop everything in the bowl except the salt", pick(O("object", n="all", ex=[O("salt")])), place(HELD, in_(O("bowl"))),
  note="'everything ... except' = all but the salt")
sec(H, "exclusion", "toddler-parent")
I("give him any toy but the drum", pick(O("toy", ex=[O("drum")])),
  note="'toy' is the head as said; the drum is excluded")

sec(H, "coordination", "gardener")
I("put the trowel in the bucket and the gloves on the bench", put(O("trowel"), in_(O("bucket"))),
  pick(O("glove", n="all")), place(HELD, on(O("bench"))),
  note="the second clause's bare plural 'gloves' = all")
sec(H, "coordination", "game-stream")
I("grab the sword and put it on the anvil lets go", put(O("sword"), on(O("anvil"))),
  scene=S(o("sword_1", 0.4, 0.2, size=(0.3, 0.04, 0.02)), o("anvil_1", 0.65, -0.2, size=(0.2, 0.1, 0.1), receptacle=True)),
  out=["sword_1", "anvil_1"], note="pick + place of 'it'")

sec(H, "relation", "museum")
I("Take the coin beside the medal.", pick(O("coin"), nxt(O("medal"))),
  scene=S(o("medal_1", 0.5, 0.2, size=(0.05, 0.05, 0.005)), o("coin_1", 0.5, 0.12, size=(0.03, 0.03, 0.005)),
          o("coin_2", 0.45, -0.3, size=(0.03, 0.03, 0.005))), out=["coin_1"], note="coin_1 lies beside the medal")
sec(H, "relation", "toddler-parent")
I("get the bunny on the chair", pick(O("bunny"), on(O("chair"))),
  scene=S(o("chair_1", 0.6, 0.2, size=(0.3, 0.3, 0.4), receptacle=True, graspable=False),
          o("bunny_1", 0.6, 0.2, z=0.45, size=(0.1, 0.08, 0.12)), o("bunny_2", 0.4, -0.2, size=(0.1, 0.08, 0.12))),
  out=["bunny_1"], note="bunny_1 sits on the chair")
sec(H, "relation", "radio-protocol")
I("Arm one, take the canister right of the drum, over", pick(O("canister"), right(O("drum"))),
  scene=S(o("drum_1", 0.5, 0.0), o("canister_1", 0.5, -0.2), o("canister_2", 0.5, 0.2), cam=False),
  out=["canister_1"], note="robot frame only: right of the drum = -y")

sec(H, "region", "retail-shelf")
I("face the jar to the front of the shelf", put(O("jar"), on(O("shelf", region="front"))),
  note="a region of a named shelf")
sec(H, "region", "craft-table")
I("grab the scissors on the right side of the table", pick(O("scissors"), on(T("right"))))

sec(H, "part", "toddler-parent")
I("put the sock in the top drawer", put(O("sock"), in_(O("drawer", part="top drawer"))),
  scene=S(o("sock_1", 0.35, 0.2, size=(0.15, 0.08, 0.02)), o("dresser_1", 0.6, -0.2, size=(0.4, 0.3, 0.5), graspable=False),
          o("drawer_1", 0.6, -0.2, part="top drawer", part_of="dresser_1", z=0.42, graspable=False, receptacle=True),
          o("drawer_2", 0.6, -0.2, part="bottom drawer", part_of="dresser_1", z=0.12, graspable=False, receptacle=True)),
  out=["sock_1", "drawer_1"], note="top drawer = drawer_1")

sec(H, "multiword", "gardener")
I("hand me the pruning shears", pick(O("pruning shears")),
  scene=S(o("pruning-shears_1", 0.45, 0.2, size=(0.2, 0.06, 0.02)), o("shears_1", 0.45, -0.2, size=(0.3, 0.08, 0.02))),
  out=["pruning-shears_1"], note="the full name fits one object; the plain shears only by head noun")
sec(H, "multiword", "museum")
I("Take the snuff box.", pick(O("snuff box")),
  scene=S(o("snuff-box_1", 0.45, 0.2, size=(0.06, 0.04, 0.02)), o("jewel-box_1", 0.45, -0.2, size=(0.1, 0.08, 0.05))),
  out=["snuff-box_1"], note="two boxes with different names")

sec(H, "attribute", "retail-shelf")
I("grab the orange bottle", pick(O("bottle", "orange")),
  scene=S(o("bottle_1", 0.45, 0.2, "orange"), o("bottle_2", 0.45, 0.0, "green"), o("orange_1", 0.5, -0.2)),
  out=["bottle_1"], note="'orange' is the colour here; the fruit is not a bottle")
sec(H, "attribute", "toddler-parent")
I("give her the pink spoon", pick(O("spoon", "pink")),
  scene=S(o("spoon_1", 0.45, 0.2, "blue"), o("spoon_2", 0.45, -0.2, "pink")), out=["spoon_2"], note="one pink spoon")

sec(H, "unparsed", "recipe")
I("grab the bowl we used for the batter", pick(O("bowl"), un=["used for the batter"]),
  scene=S(o("bowl_1", 0.45, 0.2), o("bowl_2", 0.45, -0.2)), out=["defer"], note="history is no slot")
sec(H, "unparsed", "game-stream")
I("grab the shiny cube omg", pick(O("cube"), un=["shiny"]),
  scene=S(o("cube_1", 0.45, 0.2), o("cube_2", 0.45, -0.2)), out=["defer"], note="'shiny' (finish) has no attribute key")
sec(H, "unparsed", "craft-table")
I("take the glue stick with the cap off", pick(O("glue stick"), un=["cap off"]),
  scene=S(o("glue-stick_1", 0.45, 0.0, size=(0.03, 0.03, 0.1))), out=["defer"], note="a cap state is reported")

sec(H, "plain", "craft-table")
I("put the ribbon in the box", put(O("ribbon"), in_(O("box"))),
  scene=S(o("ribbon_1", 0.4, 0.2, size=(0.1, 0.03, 0.01)), o("box_1", 0.65, -0.2, receptacle=True)),
  out=["ribbon_1", "box_1"], note="plain put")
sec(H, "plain", "recipe")
I("and now we put the pan on the stove", put(O("pan"), on(O("stove"))),
  scene=S(o("pan_1", 0.4, 0.25, size=(0.25, 0.25, 0.05)), o("stove_1", 0.65, -0.2, graspable=False)),
  out=["pan_1", "stove_1"], note="narration frame consumed")
sec(H, "plain", "retail-shelf")
I("grab the cracker box", pick(O("cracker box")),
  scene=S(o("cracker-box_1", 0.45, 0.2), o("cereal-box_1", 0.45, -0.2, size=(0.1, 0.06, 0.25))), out=["cracker-box_1"],
  note="one cracker box")
