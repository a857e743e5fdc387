"""Heldout3 split (session 4, the second fresh split, untouched), part A: ordinals,
superlatives, middle, negation, exclusion.

Voices new to the corpus: surgeon-assistant (terse instrument calls), gardener, office,
retail-shelf, craft-table, toddler-parent, game-stream (excited, interjections),
radio-protocol ("over", call signs), recipe (cooking-show narration), museum (careful
handling). Every expected program is written from the schema's meaning and
data/corpus/README.md's conventions, never from a parser run. Scene frames as in kit.py:
robot left = +y, front = nearer the robot (small x); the standard camera stands across the
table (its left = -y).

Conventions applied here beyond data/corpus/README.md (each consistent with it):

- Radio procedure words are formatting, consumed like politeness: a call sign at the start
  ("Arm one, this is base", "robot two"), "over", "out", "copy", "roger", "break", "how
  copy"; "affirmative" as a confirmation word.
- Stream interjections are fillers: "yo", "ok ok", "lets go", "chat", "omg", "no way",
  "lol", "bro", "gg".
- A bare instrument call ("Scalpel.", "Forceps, the curved ones.") is a pick (a bare
  referring phrase); "on the tray" after it in that voice is the place.
- Cooking-show narration frames are request frames, consumed: "now we're going to", "what
  we want to do is", "next up,", "and then we just".
- A museum voice's manner phrases ("gently", "with both hands" is NOT consumed: it is a
  manner of grasp the program cannot carry, so it is reported) -- only single manner words
  (gently, carefully, slowly) are consumed.
- "the nth X in from the left" = "from the left".
"""
# flake8: noqa
from build import I, sec
from kit import *

H = "heldout3"

# --------------------------------------------------------------- ordinals
sec(H, "ordinal", "gardener")
I("grab the second seed tray from the left", pick(O("seed tray"), af=[("leftmost", 2)]),
  scene=S(*row("seed tray", 4, size=(0.2, 0.15, 0.05)), cam=False), out=["seed-tray_2"],
  note="robot frame only (no camera): from +y the second is seed-tray_2")
I("pick up the third pot from the right, the terracotta one", pick(O("pot", m="terracotta"), af=[("rightmost", 3)]),
  scene=S(*row("pot", 5, dy=-0.12, material="terracotta"), cam=False), out=["pot_3"],
  note="all five are terracotta; robot frame only; from the robot's right 5, 4, 3")
I("take the second watering can from the front", pick(O("watering can"), af=[("frontmost", 2)]),
  scene=S(*col("watering can", 3, size=(0.2, 0.1, 0.2)), cam=False), out=["watering-can_2"],
  note="robot front = small x: 1, 2")

sec(H, "ordinal", "office")
I("hand me the second stapler from your left", pick(O("stapler"), af=[("leftmost", 2)], cue="robot"),
  scene=S(*row("stapler", 4)), out=["stapler_2"], note="'your left' = robot frame even with the camera present")
I("grab the third binder from the left", pick(O("binder"), af=[("leftmost", 3)]),
  scene=S(*row("binder", 4)), out=["defer"],
  note="no cue, camera across: robot gives binder_3, the camera binder_2")
I("the last mug on the right is mine, bring it over", pick(O("mug"), af=["rightmost"]),
  scene=S(*row("mug", 3), cam=False), out=["mug_3"], note="'the last ... on the right' = rightmost; robot only")

sec(H, "ordinal", "retail-shelf")
I("pull the second cereal box from the left", pick(O("cereal box"), af=[("leftmost", 2)]),
  scene=S(*row("cereal box", 4, dy=-0.15, size=(0.1, 0.06, 0.25)), cam=False), out=["cereal-box_2"],
  note="robot frame only")
I("take the fourth jar in from the right", pick(O("jar"), af=[("rightmost", 4)]),
  scene=S(*row("jar", 5, dy=-0.12), cam=False), out=["jar_2"], note="'in from the right' = from the right: 5, 4, 3, 2")
I("grab the second red can from the left", pick(O("can", "red"), af=[("leftmost", 2)]),
  scene=S(*row("can", 5, dy=-0.12, colors=["red", "white", "white", "red", "red"]), cam=False), out=["can_4"],
  note="red cans from the left: 1, 4, 5; the second can overall is white")

sec(H, "ordinal", "game-stream")
I("yo grab the second cube from the left lets go", pick(O("cube"), af=[("leftmost", 2)]),
  scene=S(*row("cube", 3)), out=["cube_2"], note="of three the second is the middle in both frames; interjections are fillers")
I("ok ok the third ball from the right chat", pick(O("ball"), af=[("rightmost", 3)]),
  scene=S(*row("ball", 4, dy=-0.15), cam=False), out=["ball_2"], note="robot only: from the right 4, 3, 2")

sec(H, "ordinal", "radio-protocol")
I("Arm one, pick the second canister from the left, over", pick(O("canister"), af=[("leftmost", 2)]),
  scene=S(*row("canister", 4), cam=False), out=["canister_2"], note="call sign and 'over' are procedure words")
I("Robot two, take the third crate from the front, how copy", pick(O("crate"), af=[("frontmost", 3)]),
  scene=S(*col("crate", 4, dx=0.15, size=(0.12, 0.12, 0.1))), out=["defer"],
  note="no cue, camera across: robot front gives crate_3, the camera's front gives crate_2")

sec(H, "ordinal", "craft-table")
I("pass me the second spool of thread from the left", pick(O("thread spool"), af=[("leftmost", 2)]),
  scene=S(*row("spool", 3), cam=False), out=["defer"],
  note="'a spool of thread' names the vessel by its contents ('thread spool', README session 5); the scene says only "
  "'spool': the head noun alone is not unique, so it asks (relabelled in session 5)")

# --------------------------------------------------------------- superlatives
sec(H, "superlative", "gardener")
I("pick the biggest tomato off the vine", pick(O("tomato"), on(O("vine")), af=["largest"]))
I("take the smallest pot", pick(O("pot"), af=["smallest"]),
  scene=S(o("pot_1", 0.4, 0.2, size=(0.15, 0.15, 0.14)), o("pot_2", 0.45, 0.0, size=(0.09, 0.09, 0.08)),
          o("pot_3", 0.5, -0.2, size=(0.12, 0.12, 0.11))), out=["pot_2"], note="volumes: pot_2 is clearly the smallest")
I("grab the trowel closest to the hose", pick(O("trowel"), closest(O("hose"))),
  scene=S(o("hose_1", 0.5, 0.3, size=(0.2, 0.2, 0.08)), o("trowel_1", 0.45, 0.15, size=(0.25, 0.06, 0.03)),
          o("trowel_2", 0.5, -0.2, size=(0.25, 0.06, 0.03))), out=["trowel_1"], note="distances to the hose .16 vs .5")

sec(H, "superlative", "office")
I("get me the tallest binder", pick(O("binder"), af=["tallest"]),
  scene=S(o("binder_1", 0.45, 0.2, size=(0.05, 0.25, 0.3)), o("binder_2", 0.45, 0.0, size=(0.05, 0.25, 0.22)),
          o("binder_3", 0.45, -0.2, size=(0.05, 0.25, 0.26))), out=["binder_1"], note="heights .30 .22 .26")
I("the pen farthest from the laptop, please", pick(O("pen"), farthest(O("laptop"))),
  scene=S(o("laptop_1", 0.6, -0.3, size=(0.3, 0.22, 0.02)), o("pen_1", 0.55, -0.1, size=(0.14, 0.01, 0.01)),
          o("pen_2", 0.4, 0.3, size=(0.14, 0.01, 0.01))), out=["pen_2"], note="pen_2 is ~0.63 m away, pen_1 ~0.2 m")
I("grab the blue folder closest to you", pick(O("folder", "blue"), af=["frontmost"], cue="robot"),
  scene=S(o("folder_1", 0.3, 0.0, "red"), o("folder_2", 0.42, 0.1, "blue"), o("folder_3", 0.6, -0.1, "blue")),
  out=["folder_2"], note="folder_1 is nearer but red")

sec(H, "superlative", "toddler-parent")
I("can you get the biggest teddy for her", pick(O("teddy"), af=["largest"]),
  scene=S(o("teddy_1", 0.45, 0.2, size=(0.2, 0.15, 0.25)), o("teddy_2", 0.45, -0.2, size=(0.1, 0.08, 0.12))),
  out=["teddy_1"], note="'for her' is a benefactive like 'for me' (consumed); teddy_1 is twice the size")
I("give him the littlest spoon", pick(O("spoon"), af=["smallest"]),
  scene=S(o("spoon_1", 0.45, 0.2, size=(0.17, 0.04, 0.02)), o("spoon_2", 0.45, 0.0, size=(0.1, 0.025, 0.015))),
  out=["spoon_2"], note="'littlest' = smallest (README); 'give him' is handing over = pick")

sec(H, "superlative", "game-stream")
I("omg grab the block nearest the robot no way", pick(O("block"), af=["frontmost"], cue="robot"),
  scene=S(*col("block", 3)), out=["block_1"], note="nearest the robot = frontmost + robot cue")
I("get the smallest red gem bro", pick(O("gem", "red"), af=["smallest"]),
  scene=S(o("gem_1", 0.45, 0.2, "red", size=(0.05, 0.05, 0.04)), o("gem_2", 0.45, 0.0, "red", size=(0.03, 0.03, 0.02)),
          o("gem_3", 0.45, -0.2, "green", size=(0.02, 0.02, 0.015))), out=["gem_2"],
  note="the green gem is smaller but not red")

sec(H, "superlative", "recipe")
I("now we're going to take the largest onion", pick(O("onion"), af=["largest"]),
  scene=S(o("onion_1", 0.45, 0.2, size=(0.07, 0.07, 0.07)), o("onion_2", 0.45, 0.0, size=(0.1, 0.1, 0.09))),
  out=["onion_2"], note="narration frame consumed; onion_2 is the larger")
I("what we want to do is grab the whisk closest to the bowl", pick(O("whisk"), closest(O("bowl"))),
  scene=S(o("bowl_1", 0.5, -0.25), o("whisk_1", 0.5, 0.25, size=(0.25, 0.06, 0.06)),
          o("whisk_2", 0.5, -0.05, size=(0.25, 0.06, 0.06))), out=["whisk_2"], note="distances to the bowl .2 vs .5")

sec(H, "superlative", "museum")
I("Carefully lift the smallest vase.", pick(O("vase"), af=["smallest"]),
  scene=S(o("vase_1", 0.45, 0.2, size=(0.1, 0.1, 0.25)), o("vase_2", 0.45, 0.0, size=(0.06, 0.06, 0.12)),
          o("vase_3", 0.45, -0.2, size=(0.12, 0.12, 0.3))), out=["vase_2"], note="'carefully' is a manner word, consumed")
I("Retrieve the tallest figurine, please.", pick(O("figurine"), af=["tallest"]),
  scene=S(o("figurine_1", 0.45, 0.1, size=(0.05, 0.05, 0.14)), o("figurine_2", 0.45, -0.1, size=(0.05, 0.05, 0.142))),
  out=["defer"], note="heights differ by 2 mm: a near tie, no confident rank")

# --------------------------------------------------------------- middle
sec(H, "middle", "retail-shelf")
I("grab the middle bottle of shampoo", pick(O("shampoo bottle"), af=["middle"]),
  scene=S(*row("bottle", 3), cam=False), out=["defer"],
  note="'a bottle of shampoo' names the vessel by its contents (README, session 5: 'shampoo bottle'); the scene "
  "says only 'bottle' three times: the head noun alone is not unique, so it asks (relabelled in session 5)")
I("take the can in the middle", pick(O("can"), af=["middle"]),
  scene=S(*row("can", 3)), out=["can_2"], note="the middle of three in a row is the same in every frame")
I("pull the middle box", pick(O("box"), af=["middle"]),
  scene=S(*row("box", 4)), out=["defer"], note="four boxes in a row: no single middle one")

sec(H, "middle", "craft-table")
I("pass me the middle glue stick", pick(O("glue stick"), af=["middle"]),
  scene=S(*row("glue stick", 3, size=(0.03, 0.03, 0.1))), out=["glue-stick_2"], note="three in a row: glue-stick_2")
I("grab the bead jar in the middle", pick(O("bead jar"), af=["middle"]),
  scene=S(o("bead-jar_1", 0.45, 0.25), o("bead-jar_2", 0.46, 0.0), o("bead-jar_3", 0.44, -0.25), o("scissors_1", 0.7, 0.0)),
  out=["bead-jar_2"], note="the scissors are not a bead jar; the middle of the three jars is bead-jar_2")

sec(H, "middle", "toddler-parent")
I("get the middle sippy cup, the green one", pick(O("sippy cup", "green"), af=["middle"]),
  scene=S(*row("sippy cup", 4, dy=-0.15, colors=["green", "green", "green", "pink"])), out=["sippy-cup_2"],
  note="the middle of the three green cups is sippy-cup_2; the pink one is out")

sec(H, "middle", "surgeon-assistant")
I("Middle clamp.", pick(O("clamp"), af=["middle"]),
  scene=S(*row("clamp", 3, dy=-0.1, size=(0.15, 0.05, 0.02)), cam=False), out=["clamp_2"], note="bare instrument call = pick")

sec(H, "middle", "office")
I("take the middle one of the three notebooks", pick(O("notebook"), af=["middle"]),
  scene=S(*col("notebook", 3)), out=["notebook_2"], note="'of the three' adds no count; a column's middle is frame-free")

# --------------------------------------------------------------- negation
sec(H, "negation", "gardener")
I("grab the trowel, not the rusty one", pick(O("trowel"), un=["rusty"]),
  note="rust is a condition with no attribute key: reported")
I("take the pot that isn't cracked", pick(O("pot"), un=["cracked"]),
  note="'cracked' (condition) has no attribute key: reported with its negation kept outside the span")
I("pick the seedling not in the tray", pick(O("seedling"), in_(O("tray"), neg=True)),
  scene=S(o("tray_1", 0.5, 0.2, size=(0.3, 0.22, 0.03)), o("seedling_1", 0.5, 0.2, z=0.06, size=(0.04, 0.04, 0.06)),
          o("seedling_2", 0.45, -0.2, size=(0.04, 0.04, 0.06))), out=["seedling_2"],
  note="seedling_1 stands in the tray: the negated anchor leaves seedling_2")

sec(H, "negation", "office")
I("hand me the mug, not the white one", pick(O("mug", ex=[X("white")])),
  scene=S(o("mug_1", 0.45, 0.2, "white"), o("mug_2", 0.45, -0.1, "black")), out=["mug_2"], note="the white mug is excluded")
I("get the stapler that's not on the desk", pick(O("stapler"), on(O("desk"), neg=True)))
I("take the blue pen, not the one by the laptop", pick(O("pen", "blue"), near(O("laptop"), neg=True)),
  scene=S(o("laptop_1", 0.6, 0.25, size=(0.3, 0.22, 0.02)), o("pen_1", 0.55, 0.1, "blue", size=(0.14, 0.01, 0.01)),
          o("pen_2", 0.4, -0.3, "blue", size=(0.14, 0.01, 0.01))), out=["pen_2"],
  note="'not the one by the laptop' negates the near anchor: pen_1 is 4 cm from the laptop's edge, pen_2 far")

sec(H, "negation", "craft-table")
I("grab the scissors, not the big ones", pick(O("scissors", ex=[X(s="large")])),
  scene=S(o("scissors_1", 0.45, 0.2, size_attr="large", size=(0.25, 0.09, 0.02)),
          o("scissors_2", 0.45, -0.1, size_attr="small", size=(0.12, 0.05, 0.01))), out=["scissors_2"],
  note="'big' = large; the large pair is excluded")
I("the bead that's not red", pick(O("bead", ex=[X("red")])),
  scene=S(o("bead_1", 0.45, 0.1, "red", size=(0.02, 0.02, 0.02)), o("bead_2", 0.45, -0.1, "yellow", size=(0.02, 0.02, 0.02)),
          o("bead_3", 0.5, 0.0, "blue", size=(0.02, 0.02, 0.02))), out=["defer"],
  note="two beads are not red (yellow, blue): ambiguous")

sec(H, "negation", "toddler-parent")
I("no not the rattle, the teether", pick(O("teether", ex=[O("rattle")])),
  scene=S(o("rattle_1", 0.45, 0.15), o("teether_1", 0.45, -0.15)), out=["teether_1"],
  cls="correction", note="a correction marked by 'not' stays an exclusion (README, session 3); relabelled in "
  "session 5 (the first label had no exclude)")
I("give her the cup that's not pink", pick(O("cup", ex=[X("pink")])),
  scene=S(o("cup_1", 0.45, 0.15, "pink"), o("cup_2", 0.45, -0.15, "purple")), out=["cup_2"], note="only one cup is not pink")

sec(H, "negation", "museum")
I("Take the plate not on the stand, gently.", pick(O("plate"), on(O("stand"), neg=True)),
  scene=S(o("stand_1", 0.55, 0.2, size=(0.15, 0.15, 0.1), receptacle=True),
          o("plate_1", 0.55, 0.2, z=0.11, size=(0.2, 0.2, 0.02)), o("plate_2", 0.45, -0.2, size=(0.2, 0.2, 0.02))),
  out=["plate_2"], note="plate_1 rests on the stand")

sec(H, "negation", "radio-protocol")
I("Base to arm, take the cylinder not the grey one, over", pick(O("cylinder", ex=[X("gray")])),
  scene=S(o("cylinder_1", 0.45, 0.15, "gray"), o("cylinder_2", 0.45, -0.15, "orange")), out=["cylinder_2"],
  note="'grey' = gray; procedure words consumed")

# --------------------------------------------------------------- exclusion
sec(H, "exclusion", "office")
I("grab anything except the stapler", pick(O("object", ex=[O("stapler")])),
  scene=S(o("stapler_1", 0.45, 0.15), o("mug_1", 0.45, -0.15)), out=["mug_1"], note="one object is left")
I("take any pen but the red one", pick(O("pen", ex=[X("red")])),
  scene=S(o("pen_1", 0.45, 0.2, "red"), o("pen_2", 0.45, 0.0, "black"), o("pen_3", 0.45, -0.2, "blue")),
  out=["defer"], note="'any' still needs one referent: two pens are left, ambiguous")

sec(H, "exclusion", "retail-shelf")
I("pull every can except the dented one", pick(O("can", n="all"), un=["dented"]),
  note="'dented' has no attribute key: reported")
I("take a box other than the cracker box", pick(O("box", ex=[O("cracker box")])),
  scene=S(o("cracker-box_1", 0.45, 0.2), o("box_1", 0.45, -0.15)), out=["box_1"],
  note="'other than' = except; the only box left is box_1")

sec(H, "exclusion", "gardener")
I("grab one of the pots, just not the blue one", pick(O("pot", ex=[X("blue")])),
  scene=S(o("pot_1", 0.45, 0.2, "blue"), o("pot_2", 0.45, -0.2, "brown")), out=["pot_2"],
  note="'one of the pots' = one pot; the blue one is excluded")

sec(H, "exclusion", "craft-table")
I("pass me anything but the glue gun", pick(O("object", ex=[O("glue gun")])),
  scene=S(o("glue-gun_1", 0.45, 0.2), o("ribbon_1", 0.45, 0.0), o("scissors_1", 0.45, -0.2)), out=["defer"],
  note="two objects remain (ribbon, scissors): ambiguous")
I("grab the beads except the blue ones", pick(O("bead", n="all", ex=[X("blue")])))

sec(H, "exclusion", "game-stream")
I("lol grab any cube except the green one", pick(O("cube", ex=[X("green")])),
  scene=S(o("cube_1", 0.45, 0.15, "green"), o("cube_2", 0.45, -0.15, "purple")), out=["cube_2"], note="one non-green cube")

sec(H, "exclusion", "museum")
I("Retrieve an item, excluding the urn.", pick(O("object", ex=[O("urn")])),
  scene=S(o("urn_1", 0.45, 0.15), o("coin_1", 0.45, -0.15, size=(0.03, 0.03, 0.005))), out=["coin_1"],
  note="'an item' = object; the urn is excluded")
I("Take every item apart from the mask.", pick(O("object", n="all", ex=[O("mask")])),
  note="'apart from' = except; every item = count all")
