"""Held-out split, part E: words the program cannot carry, frame conflicts, cue scope, and
the thinner classes filled up across the voices; scenes where deferring is the right answer.

HELD OUT (session 3): nobody but its author reads this file or heldout.jsonl; no parser or
grounding change is tuned on it. Written by hand, labels from the schema's meaning."""
# flake8: noqa
from build import I, sec
from kit import *

sink = dict(size=(0.4, 0.3, 0.15), graspable=False, receptacle=True)
shelf = dict(size=(0.25, 0.5, 0.3), graspable=False, receptacle=True)
two_cups = [o("cup_1", 0.45, 0.13), o("cup_2", 0.45, -0.13)]

# --------------------------------------------------------------- words without a slot
sec("heldout", "unparsed", "crowd")
I("the upside-down bowl on the rack", pick(O("bowl"), on(O("rack")), un=["upside-down"]),
  scene=S(o("rack_1", 0.5, 0.2), o("bowl_1", 0.5, 0.2, z=0.15), o("bowl_2", 0.4, -0.2)), out=["defer"])
I("the plate with the chipped rim", pick(O("plate"), un=["chipped rim"]),
  scene=S(o("plate_1", 0.45, 0.15), o("plate_2", 0.45, -0.15)), out=["defer"])
I("the spoon that's halfway in the jar", pick(O("spoon"), in_(O("jar")), un=["halfway"]),
  scene=S(o("jar_1", 0.5, 0.2), o("spoon_1", 0.5, 0.2, z=0.12), o("spoon_2", 0.4, -0.2)), out=["defer"],
  note="'in the jar' is carried, 'halfway' is not")
I("the mug turned on its side", pick(O("mug"), un=["turned on its side"]),
  scene=S(o("mug_1", 0.45, 0.0)), out=["defer"])
I("the left cup, it's the hot one", pick(O("cup"), af=["leftmost"], un=["hot"]),
  scene=S(*row("cup", 2, y0=0.15, dy=-0.3), cam=False), out=["defer"],
  note="the left cup is clear, but 'hot' is reported, so it never executes")

sec("heldout", "unparsed", "spoken")
I("uh the cup I used yesterday", pick(O("cup"), un=["used yesterday"]), scene=S(*two_cups), out=["defer"])

sec("heldout", "unparsed", "typed")
I("grab the mug w/ the lid on", pick(O("mug"), un=["lid on"]),
  scene=S(o("mug_1", 0.45, 0.13), o("mug_2", 0.45, -0.13)), out=["defer"])
I("the bowl thats kinda dented", pick(O("bowl"), un=["kinda dented"]))

sec("heldout", "unparsed", "benchmark-paraphrase")
I("put the bowl in the drawer, open end facing up", put(O("bowl"), in_(O("drawer")), dun=["open end facing up"]),
  scene=S(o("bowl_1", 0.4, 0.15), o("drawer_1", 0.65, -0.2, size=(0.28, 0.28, 0.1), graspable=False, receptacle=True)),
  out=["bowl_1", "defer"], note="'open' here is a noun modifier, not the unsupported verb")

sec("heldout", "unparsed", "formal")
I("Retrieve the mug that was washed most recently.", pick(O("mug"), un=["washed most recently"]),
  scene=S(o("mug_1", 0.45, 0.13), o("mug_2", 0.45, -0.13)), out=["defer"])

sec("heldout", "unparsed", "question")
I("can you get the bottle that's almost empty?", pick(O("bottle"), un=["almost empty"]),
  scene=S(o("bottle_1", 0.45, 0.13), o("bottle_2", 0.45, -0.13)), out=["defer"])

sec("heldout", "unparsed", "caregiver")
I("the cup with the bendy straw, bring it here", pick(O("cup"), un=["bendy straw"]),
  scene=S(*two_cups), out=["defer"])

sec("heldout", "unparsed", "child")
I("the block that looks like a house", pick(O("block"), un=["looks like a house"]),
  scene=S(o("block_1", 0.45, 0.13), o("block_2", 0.45, -0.13)), out=["defer"])

sec("heldout", "unparsed", "non-native")
I("take the apple which is little bit rotten", pick(O("apple"), un=["little bit rotten"]),
  scene=S(o("apple_1", 0.45, 0.13), o("apple_2", 0.45, -0.13)), out=["defer"],
  note="'little bit' is a degree word of 'rotten', not a size")

sec("heldout", "unparsed", "manual")
I("Place the jar on the shelf, label facing outward.", put(O("jar"), on(O("shelf")), dun=["label facing outward"]))

# --------------------------------------------------------------- frame conflicts
sec("heldout", "frame-conflict", "crowd")
I("the block left of the cup, from my side as well as yours",
  pick(O("block"), left(O("cup")), conflict=["user", "robot"]),
  scene=S(o("cup_1", 0.5, 0.0), o("block_1", 0.5, 0.15), o("block_2", 0.5, -0.15)), out=["defer"])
sec("heldout", "frame-conflict", "spoken")
I("from your view and, um, mine, the cup on the left", pick(O("cup"), af=["leftmost"], conflict=["robot", "user"]),
  scene=S(*row("cup", 2)), out=["defer"])
I("pick the frontmost apple, from the camera's view and from the robot's view",
  pick(O("apple"), af=["frontmost"], conflict=["camera", "robot"]), scene=S(*col("apple", 3)), out=["defer"],
  src="crowd")
sec("heldout", "frame-conflict", "question")
I("can you take the bowl on my right, as you see it?", pick(O("bowl"), af=["rightmost"], conflict=["user", "robot"]),
  scene=S(*row("bowl", 2)), out=["defer"])
sec("heldout", "frame-conflict", "manual")
I("Take the rightmost cup in the robot frame from the user's point of view.",
  pick(O("cup"), af=["rightmost"], conflict=["robot", "user"]), scene=S(*row("cup", 3), user=True), out=["defer"])

# --------------------------------------------------------------- verbs
sec("heldout", "verb", "crowd")
I("fetch the tennis ball and bring it to the basket", pick(O("tennis ball")), place(HELD, in_(O("basket"))),
  scene=S(o("tennis-ball_1", 0.4, 0.15, size=(0.07, 0.07, 0.07)), o("apple_1", 0.4, -0.05), o("basket_1", 0.65, -0.2)),
  out=["tennis-ball_1", "basket_1"])
I("hand the apple over", pick(O("apple")), scene=S(o("apple_1", 0.45, 0.13), o("pear_1", 0.45, -0.13)),
  out=["apple_1"])
I("pop the lid onto the jar", put(O("lid"), on(O("jar"))),
  scene=S(o("lid_1", 0.4, 0.15, size=(0.08, 0.08, 0.02)), o("jar_1", 0.6, -0.15)), out=["lid_1", "jar_1"])
I("lift the glass and set it back down on the coaster", pick(O("glass")), place(HELD, on(O("coaster"))),
  scene=S(o("glass_1", 0.4, 0.15), o("coaster_1", 0.6, -0.15, size=(0.1, 0.1, 0.01), receptacle=True)),
  out=["glass_1", "coaster_1"])
I("remove the banana from the bowl", pick(O("banana"), in_(O("bowl"))),
  scene=S(o("bowl_1", 0.5, 0.2, size=(0.2, 0.2, 0.07)), o("banana_1", 0.5, 0.2, z=0.035), o("banana_2", 0.4, -0.2)),
  out=["banana_1"], note="'from' a container = in")
I("collect the spoon", pick(O("spoon")), scene=S(o("spoon_1", 0.45, 0.13), o("fork_1", 0.45, -0.13)), out=["spoon_1"])
I("carry the bowl over to the sink", put(O("bowl"), in_(O("sink"))),
  scene=S(o("bowl_1", 0.4, 0.15), o("sink_1", 0.65, -0.2, **sink)), out=["bowl_1", "sink_1"])
I("hang the towel on the hook", put(O("towel"), on(O("hook"))))
sec("heldout", "verb-unsupported", "crowd")
I("swap the cup and the bowl", err=True, scene=S(o("cup_1", 0.45, 0.15), o("bowl_1", 0.45, -0.15)), out=["defer"],
  note="exchanging positions is not one pick-and-place the program can state")
I("squeeze the sponge", err=True)

# --------------------------------------------------------------- coordination
sec("heldout", "coordination", "crowd")
I("the lime goes in the bowl and the lemon on the plate", put(O("lime"), in_(O("bowl"))), put(O("lemon"), on(O("plate"))),
  scene=S(o("lime_1", 0.35, 0.2), o("lemon_1", 0.35, -0.05), o("bowl_1", 0.65, 0.2), o("plate_1", 0.65, -0.2)),
  out=["lime_1", "bowl_1", "lemon_1", "plate_1"])
sec("heldout", "coordination", "spoken")
I("put the fork, the knife, and the spoon in the drawer", put(O("fork"), in_(O("drawer"))),
  put(O("knife"), in_(O("drawer"))), put(O("spoon"), in_(O("drawer"))),
  scene=S(o("fork_1", 0.35, 0.25), o("knife_1", 0.35, 0.1), o("spoon_1", 0.35, -0.05),
          o("drawer_1", 0.65, -0.2, size=(0.3, 0.3, 0.1), graspable=False, receptacle=True)),
  out=["fork_1", "drawer_1", "knife_1", "drawer_1", "spoon_1", "drawer_1"])
sec("heldout", "coordination", "question")
I("could you put the cup and the saucer on the tray?", put(O("cup"), on(O("tray"))), put(O("saucer"), on(O("tray"))),
  scene=S(o("cup_1", 0.35, 0.2), o("saucer_1", 0.35, -0.05, size=(0.14, 0.14, 0.02)), o("tray_1", 0.65, -0.15)),
  out=["cup_1", "tray_1", "saucer_1", "tray_1"])
sec("heldout", "coordination", "formal")
I("Place the red block atop the blue block, then the green block atop the red one.",
  put(O("block", "red"), on(O("block", "blue"))), put(O("block", "green"), on(O("block", "red"))),
  scene=S(o("block_1", 0.35, 0.2, "red"), o("block_2", 0.55, -0.1, "blue"), o("block_3", 0.35, -0.25, "green")),
  out=["block_1", "block_2", "block_3", "block_1"])
sec("heldout", "coordination", "terse")
I("mustard and mayo, basket", put(O("mustard"), in_(O("basket"))), put(O("mayo"), in_(O("basket"))),
  scene=S(o("mustard_1", 0.4, 0.2), o("mayo_1", 0.4, 0.0), o("ketchup_1", 0.35, -0.15), o("basket_1", 0.65, -0.2)),
  out=["mustard_1", "basket_1", "mayo_1", "basket_1"])
sec("heldout", "coordination", "caregiver")
I("move her cup and her spoon onto the tray", put(O("cup"), on(O("tray"))), put(O("spoon"), on(O("tray"))),
  scene=S(o("cup_1", 0.35, 0.2), o("spoon_1", 0.35, 0.0), o("tray_1", 0.65, -0.15)),
  out=["cup_1", "tray_1", "spoon_1", "tray_1"])

# --------------------------------------------------------------- cue scope
sec("heldout", "cue-scope", "crowd")
I("from the camera's angle, the bowl on the right goes on the plate",
  put(O("bowl"), on(O("plate")), af=["rightmost"], cue="camera"),
  scene=S(*row("bowl", 2, x=0.35), o("plate_1", 0.7, 0.0)), out=["bowl_1", "plate_1"], note="camera right = +y")
sec("heldout", "cue-scope", "spoken")
I("okay from my side: grab the cup on the left and put it behind the bowl",
  pick(O("cup"), af=["leftmost"], cue="user"), place(HELD, behind(O("bowl")), cue="user"),
  scene=S(*row("cup", 2, x=0.35), o("bowl_1", 0.6, -0.25), user=True), out=["cup_2", "bowl_1"],
  note="user across the table: left = -y; behind = farther from the user, one defined spot")
sec("heldout", "cue-scope", "formal")
I("In the robot's frame of reference, move the frontmost can to the left of the box.",
  pick(O("can"), af=["frontmost"], cue="robot"), place(HELD, left(O("box")), cue="robot"),
  scene=S(*col("can", 3, y=-0.2), o("box_1", 0.6, 0.1)), out=["can_1", "box_1"])
sec("heldout", "cue-scope", "question")
I("from where you're standing, can you take the bottle behind the jar and put it on the tray?",
  pick(O("bottle"), behind(O("jar")), cue="robot"), place(HELD, on(O("tray")), cue="robot"),
  scene=S(o("jar_1", 0.5, 0.15), o("bottle_1", 0.66, 0.15), o("bottle_2", 0.34, 0.15), o("tray_1", 0.55, -0.25)),
  out=["bottle_1", "tray_1"])
sec("heldout", "cue-scope", "typed")
I("camera pov: leftmost apple -> basket", put(O("apple"), in_(O("basket")), af=["leftmost"], cue="camera"),
  scene=S(*row("apple", 3, x=0.35), o("basket_1", 0.7, 0.0)), out=["apple_3", "basket_1"])
I("mug on the tray, spoon to the right of it from ur view", put(O("mug"), on(O("tray")), cue="robot"),
  pick(O("spoon"), cue="robot"), place(HELD, right(DEST), cue="robot"),
  scene=S(o("mug_1", 0.35, 0.2), o("spoon_1", 0.35, -0.1), o("tray_1", 0.62, 0.0)),
  out=["mug_1", "tray_1", "spoon_1", ["tray_1", "mug_1"]],
  note="a cue at the end of the sentence applies to every primitive; 'it' = the tray or the mug now on it")

# --------------------------------------------------------------- middle
sec("heldout", "middle", "spoken")
I("the, um, the middle one of the mugs", pick(O("mug"), af=["middle"]), scene=S(*row("mug", 3)), out=["mug_2"])
sec("heldout", "middle", "typed")
I("grab the center bottle", pick(O("bottle"), af=["center"]),
  scene=S(o("bottle_1", 0.3, 0.3), o("bottle_2", 0.5, 0.0), o("bottle_3", 0.7, -0.3)), out=["bottle_2"])
sec("heldout", "middle", "crowd")
I("the middle mug in that column", pick(O("mug"), af=["middle"], un=["column"]),
  scene=S(*col("mug", 3, dx=0.15)), out=["defer"], note="'column' has no slot")

# --------------------------------------------------------------- ellipsis
sec("heldout", "ellipsis", "crowd")
I("cup onto the saucer, and then lay the teaspoon beside it", put(O("cup"), on(O("saucer"))), pick(O("teaspoon")),
  place(HELD, nxt(DEST)),
  scene=S(o("cup_1", 0.35, 0.2), o("teaspoon_1", 0.35, -0.15, size=(0.12, 0.025, 0.015)), o("saucer_1", 0.62, 0.0, size=(0.14, 0.14, 0.02),
                                                                  receptacle=True)),
  out=["cup_1", "saucer_1", "teaspoon_1", ["saucer_1", "cup_1"]], note="'it' = the saucer or the cup now on it")
sec("heldout", "ellipsis", "formal")
I("Place the bowl on the mat, and subsequently the plate in front of it.", put(O("bowl"), on(O("mat"))),
  pick(O("plate")), place(HELD, front(DEST)),
  scene=S(o("bowl_1", 0.35, 0.25), o("plate_1", 0.35, -0.2), o("mat_1", 0.62, 0.0, size=(0.3, 0.2, 0.01), receptacle=True)),
  out=["bowl_1", "mat_1", "plate_1", "defer"], note="in front of: robot and camera views disagree")
sec("heldout", "ellipsis", "question")
I("could you put the lemon in the bowl, and the lime there too?", put(O("lemon"), in_(O("bowl"))), pick(O("lime")),
  place(HELD, in_(DEST)),
  scene=S(o("lemon_1", 0.35, 0.2), o("lime_1", 0.35, -0.1), o("bowl_1", 0.65, 0.0)),
  out=["lemon_1", "bowl_1", "lime_1", "bowl_1"], note="'there too' = the same destination")

# --------------------------------------------------------------- other
sec("heldout", "other", "crowd")
I("put one of the pears in the bowl and the other pear next to it", put(O("pear"), in_(O("bowl"))),
  pick(O("pear", other=True)), place(HELD, nxt(DEST)),
  scene=S(o("pear_1", 0.35, 0.2), o("pear_2", 0.35, -0.2), o("bowl_1", 0.65, 0.0)), out=["defer"],
  note="'one of the pears' = either: the program cannot say so; grounding asks")
sec("heldout", "other", "formal")
I("Take the green cup to the sink, then bring the other cup to the tray.",
  put(O("cup", "green"), in_(O("sink"))), put(O("cup", other=True), on(O("tray"))),
  scene=S(o("cup_1", 0.35, 0.2, "green"), o("cup_2", 0.35, -0.05, "white"), o("sink_1", 0.65, 0.25, **sink),
          o("tray_1", 0.65, -0.25)), out=["cup_1", "sink_1", "cup_2", "tray_1"])
sec("heldout", "other", "question")
I("could you put the big bowl on the shelf and the other bowl in the sink?",
  put(O("bowl", s="large"), on(O("shelf"))), put(O("bowl", other=True), in_(O("sink"))),
  scene=S(o("bowl_1", 0.35, 0.2, size=(0.2, 0.2, 0.08), size_attr="large"),
          o("bowl_2", 0.35, -0.05, size=(0.11, 0.11, 0.05), size_attr="small"), o("shelf_1", 0.68, 0.25, **shelf),
          o("sink_1", 0.65, -0.25, **sink)), out=["bowl_1", "shelf_1", "bowl_2", "sink_1"])
sec("heldout", "other", "typed")
I("put the blue mug in the box n the other 1 on the plate", put(O("mug", "blue"), in_(O("box"))),
  put(O("mug", other=True), on(O("plate"))),
  scene=S(o("mug_1", 0.35, 0.25, "blue"), o("mug_2", 0.35, 0.05, "red"), o("mug_3", 0.35, -0.15, "white"),
          o("box_1", 0.65, 0.2, size=(0.2, 0.2, 0.12)), o("plate_1", 0.65, -0.2)),
  out=["mug_1", "box_1", "defer"], note="two mugs are 'other' than the blue one")

# --------------------------------------------------------------- pronouns
sec("heldout", "pronoun", "caregiver")
I("whatever you've got in your hand, put it on her plate", place(HELD, on(O("plate"))),
  scene=S(o("spoon_1", 0.3, 0.0, z=0.3), o("plate_1", 0.6, 0.15), o("cup_1", 0.6, -0.15), held="spoon_1"),
  out=["plate_1"])
sec("heldout", "pronoun", "child")
I("put it in the box now", place(HELD, in_(O("box"))),
  scene=S(o("duck_1", 0.3, 0.0, z=0.3), o("box_1", 0.6, 0.1, size=(0.2, 0.2, 0.12)), held="duck_1"), out=["box_1"])
sec("heldout", "pronoun", "question")
I("can you set what you're holding on the shelf?", place(HELD, on(O("shelf"))),
  scene=S(o("jar_1", 0.3, 0.0, z=0.3), o("shelf_1", 0.68, 0.1, **shelf), o("tray_1", 0.55, -0.25), held="jar_1"),
  out=["shelf_1"])

# --------------------------------------------------------------- exclusion, comparatives, negation
sec("heldout", "exclusion", "typed")
I("any block other than the orange ones", pick(O("block", ex=[X("orange")])),
  scene=S(o("block_1", 0.45, 0.2, "orange"), o("block_2", 0.45, 0.0, "orange"), o("block_3", 0.45, -0.2, "purple")),
  out=["block_3"])
sec("heldout", "exclusion", "formal")
I("Retrieve one item, excluding the bottle.", pick(O("object", ex=[O("bottle")])),
  scene=S(o("bottle_1", 0.45, 0.13), o("cup_1", 0.45, -0.13)), out=["cup_1"])
sec("heldout", "comparative", "question")
I("can you grab whichever vase is taller?", pick(O("vase"), af=["tallest"]),
  scene=S(o("vase_1", 0.45, 0.15, size=(0.1, 0.1, 0.17)), o("vase_2", 0.45, -0.15, size=(0.1, 0.1, 0.28))),
  out=["vase_2"])
sec("heldout", "comparative", "formal")
I("Select the box that is shorter than the bottle.", pick(O("box"), A("shorter_than", O("bottle"))),
  scene=S(o("box_1", 0.4, 0.2, size=(0.12, 0.08, 0.3)), o("box_2", 0.4, -0.1, size=(0.12, 0.08, 0.1)),
          o("bottle_1", 0.62, 0.0, size=(0.07, 0.07, 0.22))), out=["box_2"])
sec("heldout", "comparative", "spoken")
I("the smaller, uh, the smaller of the two lemons", pick(O("lemon"), af=["smallest"]),
  scene=S(o("lemon_1", 0.45, 0.13, size=(0.09, 0.07, 0.07)), o("lemon_2", 0.45, -0.13, size=(0.06, 0.05, 0.05))),
  out=["lemon_2"])
sec("heldout", "negation", "spoken")
I("not the cup on the plate, the other cup", pick(O("cup"), on(O("plate"), neg=True)),
  scene=S(o("plate_1", 0.5, 0.2), o("cup_1", 0.5, 0.2, z=0.07), o("cup_2", 0.45, -0.2)), out=["cup_2"],
  note="'the other cup' contrasts with the negated description in the same phrase: no 'other' flag")
sec("heldout", "negation", "question")
I("can you take the apple that isn't in the bowl?", pick(O("apple"), in_(O("bowl"), neg=True)),
  scene=S(o("bowl_1", 0.5, 0.2), o("apple_1", 0.5, 0.2, z=0.05), o("apple_2", 0.45, -0.2), o("apple_3", 0.35, -0.35)),
  out=["defer"], note="two apples are not in the bowl")
sec("heldout", "negation", "formal")
I("Pick up a spoon which is not on the napkin.", pick(O("spoon"), on(O("napkin"), neg=True)),
  scene=S(o("napkin_1", 0.5, 0.2, size=(0.2, 0.2, 0.005), receptacle=True), o("spoon_1", 0.5, 0.2, z=0.015),
          o("spoon_2", 0.45, -0.2)), out=["spoon_2"])

# --------------------------------------------------------------- regions, politeness, typos, plain
sec("heldout", "region", "crowd")
I("grab the tumbler toward the front of the table", pick(O("tumbler"), on(T("front"))),
  scene=S(o("tumbler_1", 0.3, 0.05), o("tumbler_2", 0.7, -0.05)), out=["defer"],
  note="front of the table: the robot's front is the camera's back")
sec("heldout", "region", "typed")
I("bowl 2 back left corner of the table pls", put(O("bowl"), on(T("back_left"))), note="'2' = to")
sec("heldout", "politeness", "caregiver")
I("when you can, could you put the glass on the nightstand, thank you", put(O("glass"), on(O("nightstand"))),
  scene=S(o("glass_1", 0.4, 0.15), o("nightstand_1", 0.62, -0.2, size=(0.3, 0.3, 0.3), graspable=False, receptacle=True)),
  out=["glass_1", "nightstand_1"])
sec("heldout", "politeness", "question")
I("would you be able to hand me the remote, please?", pick(O("remote")),
  scene=S(o("remote_1", 0.45, 0.13, size=(0.15, 0.05, 0.02)), o("phone_1", 0.45, -0.13, size=(0.15, 0.07, 0.01))),
  out=["remote_1"])
sec("heldout", "typo", "typed")
I("pikc up the grene apple", pick(O("apple", "green")),
  scene=S(o("apple_1", 0.45, 0.13, "red"), o("apple_2", 0.45, -0.13, "green")), out=["apple_2"])
I("put the forc on the napkn", put(O("fork"), on(O("napkin"))),
  scene=S(o("fork_1", 0.4, 0.15), o("napkin_1", 0.6, -0.15, size=(0.2, 0.2, 0.005), receptacle=True)),
  out=["fork_1", "napkin_1"])
sec("heldout", "plain", "crowd")
I("get the mug for me", pick(O("mug")), scene=S(o("mug_1", 0.45, 0.13, "white"), o("mug_2", 0.45, -0.13, "white")),
  out=["defer"], note="two equally good mugs")
sec("heldout", "attribute", "crowd")
I("the orange plate", pick(O("plate", "orange")),
  scene=S(o("plate_1", 0.45, 0.15, "white"), o("plate_2", 0.45, -0.15, "green")), out=["defer"], note="no orange plate")
