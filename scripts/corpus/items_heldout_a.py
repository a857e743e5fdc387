"""Held-out split, part A: crowd-style referring descriptions of duplicates on a table.

HELD OUT (session 3): nobody but its author reads this file or heldout.jsonl; no parser or
grounding change is tuned on it. Written by hand, labels from the schema's meaning."""
# flake8: noqa
from build import I, sec
from kit import *

# --------------------------------------------------------------- ordinals
sec("heldout", "ordinal", "crowd")
I("second bowl counting from my left", pick(O("bowl"), af=[("leftmost", 2)], cue="user"),
  scene=S(*row("bowl", 4)), out=["bowl_3"], note="no user pose: my left = camera left (-y): bowl_4, bowl_3")
I("grab the third glass from the right, robot's side", pick(O("glass"), af=[("rightmost", 3)], cue="robot"),
  scene=S(*row("glass", 5, dy=-0.12)), out=["glass_3"], note="robot right = -y: glass_5, 4, 3")
I("the apple fourth from the left", pick(O("apple"), af=[("leftmost", 4)]),
  scene=S(*row("apple", 5, dy=-0.12), cam=False), out=["apple_4"])
I("of the yellow blocks, the one second from the right", pick(O("block", "yellow"), af=[("rightmost", 2)]),
  scene=S(*row("block", 5, dy=-0.12, colors=["yellow", "red", "yellow", "yellow", "red"]), cam=False),
  out=["block_3"], note="yellow blocks from the robot's right: 4, 3, 1")
I("the very last cup on the right", pick(O("cup"), af=["rightmost"]),
  scene=S(*row("cup", 4), cam=False), out=["cup_4"], note="'last ... on the right' = rightmost")
I("third bowl from the front", pick(O("bowl"), af=[("frontmost", 3)]),
  scene=S(*col("bowl", 4, dx=0.1), cam=False), out=["bowl_3"])
I("the second-from-the-back mug", pick(O("mug"), af=[("backmost", 2)]),
  scene=S(*col("mug", 3)), out=["mug_2"], note="three in a column: second from either end is mug_2 in every frame")
I("the second tallest bottle", pick(O("bottle"), af=[("tallest", 2)]),
  scene=S(o("bottle_1", 0.45, 0.25, size=(0.07, 0.07, 0.3)), o("bottle_2", 0.45, 0.05, size=(0.07, 0.07, 0.24)),
          o("bottle_3", 0.45, -0.15, size=(0.07, 0.07, 0.16))), out=["bottle_2"])
I("the bowl that's third closest to the plate", pick(O("bowl"), closest(O("plate"), rank=3)),
  scene=S(o("plate_1", 0.5, 0.38), o("bowl_1", 0.5, 0.2), o("bowl_2", 0.5, 0.03), o("bowl_3", 0.5, -0.14),
          o("bowl_4", 0.5, -0.31)), out=["bowl_3"])
I("2nd plate from the left", pick(O("plate"), af=[("leftmost", 2)]),
  scene=S(*row("plate", 4, dy=-0.22)), out=["defer"], note="robot: plate_2; camera: plate_3")

# --------------------------------------------------------------- superlatives, relational ones
sec("heldout", "superlative", "crowd")
I("the red apple nearest the basket", pick(O("apple", "red"), closest(O("basket"))),
  scene=S(o("basket_1", 0.5, 0.32), o("apple_1", 0.5, 0.14, "green"), o("apple_2", 0.5, 0.0, "red"),
          o("apple_3", 0.5, -0.3, "red")), out=["apple_2"], note="the green apple is nearer but not red")
I("the block furthest away from the green bowl", pick(O("block"), farthest(O("bowl", "green"))),
  scene=S(o("bowl_1", 0.5, 0.3, "green"), o("bowl_2", 0.5, -0.35, "blue"), o("block_1", 0.5, 0.1),
          o("block_2", 0.5, -0.2)), out=["block_2"], note="from the blue bowl the answer would be block_1")
I("the cup closest to the blue cup", pick(O("cup"), closest(O("cup", "blue"))),
  scene=S(o("cup_1", 0.5, 0.3, "blue"), o("cup_2", 0.5, 0.14, "red"), o("cup_3", 0.5, -0.25, "red")),
  out=["cup_2"], note="the anchor cannot also be the target")
I("the glass at the very back", pick(O("glass"), af=["backmost"]),
  scene=S(*col("glass", 3)), out=["defer"], note="robot's back is glass_3, the camera's is glass_1")
I("of the lemons, the one closest to you", pick(O("lemon"), af=["frontmost"], cue="robot"),
  scene=S(*col("lemon", 3)), out=["lemon_1"])
I("the biggest of the three plates", pick(O("plate"), af=["largest"]),
  scene=S(o("plate_1", 0.5, 0.3, size=(0.18, 0.18, 0.02)), o("plate_2", 0.5, 0.0, size=(0.27, 0.27, 0.02)),
          o("plate_3", 0.5, -0.3, size=(0.2, 0.2, 0.02))), out=["plate_2"],
  note="'of the three' like 'of the two': no count")
I("smallest ball among the red ones", pick(O("ball", "red"), af=["smallest"]),
  scene=S(o("ball_1", 0.45, 0.25, "red", size=(0.09, 0.09, 0.09)), o("ball_2", 0.45, 0.05, "red", size=(0.05, 0.05, 0.05)),
          o("ball_3", 0.45, -0.2, "blue", size=(0.03, 0.03, 0.03))), out=["ball_2"])
I("the farthest left cup from where I stand", pick(O("cup"), af=["leftmost"], cue="user"),
  scene=S(*row("cup", 3), user=True), out=["cup_3"], note="user across the table: user left = -y")
I("the lime that is farthest from me", pick(O("lime"), af=["backmost"], cue="user"),
  scene=S(*col("lime", 3), user=True), out=["lime_1"], note="the user stands across the table: farthest = nearest the robot")

# --------------------------------------------------------------- middle / center
sec("heldout", "middle", "crowd")
I("the middle plate of the three", pick(O("plate"), af=["middle"]), scene=S(*row("plate", 3, dy=-0.25)),
  out=["plate_2"])
I("the mug in the center", pick(O("mug"), af=["center"]),
  scene=S(o("mug_1", 0.3, 0.3), o("mug_2", 0.5, 0.0), o("mug_3", 0.7, -0.3)), out=["mug_2"],
  note="mug_2 is the middle along both axes and at the centre of the table")
I("the block in the middle of the green ones", pick(O("block", "green"), af=["middle"]),
  scene=S(*row("block", 5, dy=-0.2, colors=["green", "red", "green", "green", "blue"])), out=["block_3"],
  note="green blocks at y .3, -.1, -.3: the middle is block_3")
I("the middle one of those four cups", pick(O("cup"), af=["middle"]),
  scene=S(*row("cup", 4)), out=["defer"], note="four cups: no single middle")
I("middle banana", pick(O("banana"), af=["middle"]), scene=S(*row("banana", 3)), out=["banana_2"])

# --------------------------------------------------------------- plain relations
sec("heldout", "relation", "crowd")
I("the cup on top of the saucer", pick(O("cup"), on(O("saucer"))),
  scene=S(o("saucer_1", 0.5, 0.2, size=(0.14, 0.14, 0.02), receptacle=True),
          o("cup_1", 0.5, 0.2, z=0.07), o("cup_2", 0.45, -0.2)), out=["cup_1"])
I("the apple to the right of the bowl, from the robot's point of view", pick(O("apple"), right(O("bowl")), cue="robot"),
  scene=S(o("bowl_1", 0.5, 0.0), o("apple_1", 0.5, 0.16), o("apple_2", 0.5, -0.16)), out=["apple_2"])
I("the fork between the plate and the mug", pick(O("fork"), *between(O("plate"), O("mug"))),
  scene=S(o("plate_1", 0.5, 0.32), o("mug_1", 0.5, -0.08), o("fork_1", 0.5, 0.13), o("fork_2", 0.35, -0.35)),
  out=["fork_1"])
I("the block under the blue one", pick(O("block"), under(O("block", "blue"))),
  scene=S(o("block_1", 0.5, 0.2, "red"), o("block_2", 0.5, 0.2, "blue", z=0.075), o("block_3", 0.45, -0.2, "red")),
  out=["block_1"], note="'the blue one' = the blue block (the noun said before)")
I("the mug left of the bowl as I see it", pick(O("mug"), left(O("bowl")), cue="user"),
  scene=S(o("bowl_1", 0.5, 0.0), o("mug_1", 0.5, 0.16), o("mug_2", 0.5, -0.16)), out=["mug_2"],
  note="no user pose: the camera's left is -y")
I("the jar behind the kettle", pick(O("jar"), behind(O("kettle"))))
I("the pear right beside the knife", pick(O("pear"), nxt(O("knife"))),
  scene=S(o("knife_1", 0.5, 0.2), o("pear_1", 0.5, 0.28), o("pear_2", 0.5, -0.3)), out=["pear_1"],
  note="'right beside' = next to ('right' an intensifier)")
I("the can in front of the cereal box from your side", pick(O("can"), front(O("cereal box")), cue="robot"),
  scene=S(o("cereal-box_1", 0.5, 0.0, size=(0.2, 0.07, 0.28)), o("can_1", 0.35, 0.0), o("can_2", 0.66, 0.0)),
  out=["can_1"])

# --------------------------------------------------------------- attributes
sec("heldout", "attribute", "crowd")
I("the pink plate", pick(O("plate", "pink")),
  scene=S(o("plate_1", 0.45, 0.15, "pink"), o("plate_2", 0.45, -0.15, "white")), out=["plate_1"])
I("the wooden bowl, not the metal one", pick(O("bowl", m="wood", ex=[X(m="metal")])),
  scene=S(o("bowl_1", 0.45, 0.15, material="metal"), o("bowl_2", 0.45, -0.15, material="wood")), out=["bowl_2"])
I("the tiny spoon", pick(O("spoon", s="small")),
  scene=S(o("spoon_1", 0.45, 0.15, size=(0.1, 0.02, 0.015), size_attr="small"),
          o("spoon_2", 0.45, -0.15, size=(0.2, 0.04, 0.02), size_attr="large")), out=["spoon_1"],
  note="'tiny' is a size word: small")
I("the white and blue mug", pick(O("mug", "white and blue")),
  scene=S(o("mug_1", 0.45, 0.15, "white and blue"), o("mug_2", 0.45, -0.15, "white")), out=["mug_1"])
I("the yellow cup", pick(O("cup", "yellow")),
  scene=S(*[o(f"cup_{i + 1}", 0.35 + 0.15 * (i // 4), 0.3 - 0.2 * (i % 4),
              ["red", "blue", "green", "red", "blue", "yellow", "green", "red"][i]) for i in range(8)]),
  out=["cup_6"], note="one yellow cup among eight")
I("the orange one", pick(O("object", "orange")),
  scene=S(o("block_1", 0.45, 0.2, "orange"), o("block_2", 0.45, 0.0, "blue"), o("cup_1", 0.45, -0.2, "white")),
  out=["block_1"])
I("the purple cup", pick(O("cup", "purple")),
  scene=S(o("cup_1", 0.45, 0.15, "red"), o("cup_2", 0.45, -0.15, "white")), out=["defer"], note="no purple cup")
I("the huge pot", pick(O("pot", s="large")),
  scene=S(o("pot_1", 0.45, 0.2, size=(0.3, 0.3, 0.18), size_attr="large"),
          o("pot_2", 0.45, -0.2, size=(0.16, 0.16, 0.1), size_attr="small")), out=["pot_1"])

# --------------------------------------------------------------- negation / exclusion
sec("heldout", "negation", "crowd")
I("whichever cup isn't blue", pick(O("cup", ex=[X("blue")])),
  scene=S(o("cup_1", 0.45, 0.15, "blue"), o("cup_2", 0.45, -0.15, "red")), out=["cup_2"])
I("the lemon near the red plate, not the one by the blue plate",
  pick(O("lemon"), near(O("plate", "red")), near(O("plate", "blue"), neg=True)),
  scene=S(o("plate_1", 0.5, 0.26, "red"), o("plate_2", 0.5, -0.26, "blue"), o("lemon_1", 0.5, 0.12),
          o("lemon_2", 0.5, -0.12)), out=["lemon_1"])
I("the block that is not on the tray", pick(O("block"), on(O("tray"), neg=True)),
  scene=S(o("tray_1", 0.5, 0.2), o("block_1", 0.5, 0.2, z=0.055), o("block_2", 0.4, -0.2)), out=["block_2"])
I("the knife that's not next to the cutting board", pick(O("knife"), nxt(O("cutting board"), neg=True)),
  scene=S(o("cutting-board_1", 0.5, 0.25, size=(0.3, 0.2, 0.02), receptacle=True), o("knife_1", 0.5, 0.12),
          o("knife_2", 0.45, -0.3)), out=["knife_2"])
I("a bowl that isn't white or black", pick(O("bowl", ex=[X("white"), X("black")])),
  scene=S(o("bowl_1", 0.45, 0.25, "white"), o("bowl_2", 0.45, 0.05, "black"), o("bowl_3", 0.45, -0.15, "green"),
          o("bowl_4", 0.45, -0.35, "white")), out=["bowl_3"])

sec("heldout", "exclusion", "crowd")
I("any of the fruits apart from the banana", pick(O("fruit", ex=[O("banana")])))
I("all of the blocks but the yellow ones", pick(O("block", n="all", ex=[X("yellow")])))
I("a mug, any mug except the green one", pick(O("mug", ex=[X("green")])),
  scene=S(o("mug_1", 0.45, 0.2, "green"), o("mug_2", 0.45, 0.0, "white"), o("mug_3", 0.45, -0.2, "red")),
  out=["defer"], note="two mugs are not green")

# --------------------------------------------------------------- comparatives
sec("heldout", "comparative", "crowd")
I("the larger one of the two pans", pick(O("pan"), af=["largest"]),
  scene=S(o("pan_1", 0.45, 0.15, size=(0.18, 0.18, 0.04)), o("pan_2", 0.45, -0.15, size=(0.28, 0.28, 0.05))),
  out=["pan_2"])
I("the plate that's smaller than the tray", pick(O("plate"), A("smaller_than", O("tray"))),
  scene=S(o("plate_1", 0.4, 0.25, size=(0.16, 0.16, 0.02)), o("plate_2", 0.4, -0.05, size=(0.34, 0.3, 0.03)),
          o("tray_1", 0.65, 0.0, size=(0.28, 0.2, 0.03))), out=["plate_1"],
  note="volumes: plate_1 0.5 l, tray 1.7 l, plate_2 3.1 l")
I("the shorter glass", pick(O("glass"), af=["shortest"]),
  scene=S(o("glass_1", 0.45, 0.15, size=(0.07, 0.07, 0.16)), o("glass_2", 0.45, -0.15, size=(0.07, 0.07, 0.09))),
  out=["glass_2"])
I("the candle that is taller than the vase", pick(O("candle"), A("taller_than", O("vase"))))
