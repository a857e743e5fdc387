"""Held-out split, part C: spoken fragments (fillers, restarts, self-corrections) and typed
chat (typos, abbreviations).

HELD OUT (session 3): nobody but its author reads this file or heldout.jsonl; no parser or
grounding change is tuned on it. Written by hand, labels from the schema's meaning."""
# flake8: noqa
from build import I, sec
from kit import *

held_cup = [o("cup_1", 0.3, 0.0, z=0.3), o("tray_1", 0.6, 0.2), o("mug_1", 0.6, -0.2)]
sink = dict(size=(0.4, 0.3, 0.15), graspable=False, receptacle=True)

# --------------------------------------------------------------- spoken
sec("heldout", "plain", "spoken")
I("okay um so the the green cup, grab it", pick(O("cup", "green")),
  scene=S(o("cup_1", 0.45, 0.12, "green"), o("cup_2", 0.45, -0.12, "red")), out=["cup_1"])
I("hmm, what about the pear? put that in the bowl", pick(O("pear")), place(HELD, in_(O("bowl"))),
  scene=S(o("pear_1", 0.4, 0.15), o("apple_1", 0.4, -0.05), o("bowl_1", 0.65, -0.2)), out=["pear_1", "bowl_1"])

sec("heldout", "relation", "spoken")
I("can you, uh, get the bowl that's, like, left of the plate? from where you are",
  pick(O("bowl"), left(O("plate")), cue="robot"),
  scene=S(o("plate_1", 0.5, 0.0), o("bowl_1", 0.5, 0.18), o("bowl_2", 0.5, -0.18)), out=["bowl_1"])
I("uhh take that one there, the bottle, by the sink", pick(O("bottle"), near(O("sink"))),
  scene=S(o("sink_1", 0.55, 0.3, **sink), o("bottle_1", 0.55, 0.1), o("bottle_2", 0.4, -0.3)), out=["bottle_1"])

sec("heldout", "plain", "spoken")
I("grab the lemon, I mean the lime", pick(O("lime")),
  scene=S(o("lemon_1", 0.45, 0.12), o("lime_1", 0.45, -0.12)), out=["lime_1"],
  note="self-correction: the later phrase replaces the retracted one (README convention)")
I("put the fork, no wait, the spoon, in the mug", put(O("spoon"), in_(O("mug"))),
  scene=S(o("fork_1", 0.4, 0.2), o("spoon_1", 0.4, 0.0), o("mug_1", 0.65, -0.2)), out=["spoon_1", "mug_1"],
  note="self-correction")
I("the red, sorry, the blue block", pick(O("block", "blue")), cls="attribute",
  scene=S(o("block_1", 0.45, 0.12, "red"), o("block_2", 0.45, -0.12, "blue")), out=["block_2"],
  note="self-correction of a colour: only the later colour counts")

sec("heldout", "pronoun", "spoken")
I("and then uh, stick it in the drawer", place(HELD, in_(O("drawer"))),
  scene=S(o("cup_1", 0.3, 0.0, z=0.3), o("drawer_1", 0.62, -0.2, size=(0.28, 0.28, 0.1), graspable=False,
                                             receptacle=True), held="cup_1"), out=["drawer_1"])
I("okay, now put it down next to the mug", place(HELD, nxt(O("mug"))), scene=S(*held_cup, held="cup_1"),
  out=["mug_1"])
I("the thing you just picked up, put it by the tray", place(HELD, near(O("tray"))),
  scene=S(*held_cup, held="cup_1"), out=["tray_1"], note="'the thing you just picked up' = the held object")

sec("heldout", "ellipsis", "spoken")
I("the mug goes on the plate and the spoon goes right next to it", put(O("mug"), on(O("plate"))),
  pick(O("spoon")), place(HELD, nxt(DEST)),
  scene=S(o("mug_1", 0.35, 0.2), o("spoon_1", 0.35, -0.2), o("plate_1", 0.62, 0.0)),
  out=["mug_1", "plate_1", "spoon_1", ["plate_1", "mug_1"]], note="'it' = the plate or the mug now on it")
I("first the apple into the bowl, then the orange, same bowl", put(O("apple"), in_(O("bowl"))),
  pick(O("orange")), place(HELD, in_(DEST)),
  scene=S(o("apple_1", 0.35, 0.2), o("orange_1", 0.35, -0.2, "orange"), o("bowl_1", 0.65, 0.0),
          o("bowl_2", 0.7, -0.35)), out=["apple_1", "defer"],
  note="two bowls: 'the bowl' is ambiguous at the first place (the apple's pick is not)")
I("so the cup goes on the tray, and um, the saucer to its left", put(O("cup"), on(O("tray"))), pick(O("saucer")),
  place(HELD, left(DEST)),
  scene=S(o("cup_1", 0.35, 0.2), o("saucer_1", 0.35, -0.2, size=(0.14, 0.14, 0.02)), o("tray_1", 0.65, 0.0)),
  out=["cup_1", "tray_1", "saucer_1", "defer"], note="to its left: robot and camera views disagree")

sec("heldout", "other", "spoken")
I("so the yellow banana goes in the basket, and uh the other one on the plate",
  put(O("banana", "yellow"), in_(O("basket"))), put(O("banana", other=True), on(O("plate"))),
  scene=S(o("banana_1", 0.35, 0.2, "yellow"), o("banana_2", 0.35, -0.05, "green"), o("basket_1", 0.65, 0.2),
          o("plate_1", 0.65, -0.2)), out=["banana_1", "basket_1", "banana_2", "plate_1"],
  note="'the other one' = the other banana")
I("after that, grab the other lemon", pick(O("lemon", other=True)),
  scene=S(o("lemon_1", 0.45, 0.12), o("lemon_2", 0.45, -0.12)), out=["defer"],
  note="no earlier primitive to be 'other' than: two lemons stay ambiguous")
I("red cup goes in the sink, and the other one, on the drying rack",
  put(O("cup", "red"), in_(O("sink"))), put(O("cup", other=True), on(O("drying rack"))),
  scene=S(o("cup_1", 0.35, 0.2, "red"), o("cup_2", 0.35, -0.05, "white"), o("sink_1", 0.65, 0.25, **sink),
          o("drying-rack_1", 0.65, -0.25, size=(0.25, 0.15, 0.12), receptacle=True)),
  out=["cup_1", "sink_1", "cup_2", "drying-rack_1"])

sec("heldout", "plural", "spoken")
I("all the spoons, um, into the cup", pick(O("spoon", n="all")), place(HELD, in_(O("cup"))),
  scene=S(o("spoon_1", 0.4, 0.2), o("spoon_2", 0.4, 0.05), o("fork_1", 0.4, -0.1), o("cup_1", 0.65, -0.2)),
  out=[["spoon_1", "spoon_2"], "cup_1"] * 2)
I("both of the mugs, yeah, on the tray", pick(O("mug", n=2)), place(HELD, on(O("tray"))),
  scene=S(o("mug_1", 0.4, 0.2), o("mug_2", 0.4, 0.0), o("tray_1", 0.65, -0.2)), out=[["mug_1", "mug_2"], "tray_1"] * 2)

sec("heldout", "cue-scope", "spoken")
I("looking from where the camera is, move the right mug next to the bowl",
  pick(O("mug"), af=["rightmost"], cue="camera"), place(HELD, nxt(O("bowl")), cue="camera"),
  scene=S(*row("mug", 2, x=0.35), o("bowl_1", 0.7, 0.0)), out=["mug_1", "bowl_1"], note="camera right = +y")

sec("heldout", "frame-conflict", "spoken")
I("the left cup, the left as I see it but from your side", pick(O("cup"), af=["leftmost"], conflict=["user", "robot"]),
  scene=S(*row("cup", 2)), out=["defer"])

sec("heldout", "unparsed", "spoken")
I("the cup, the one with the coffee still in it", pick(O("cup"), un=["coffee still in it"]),
  scene=S(o("cup_1", 0.45, 0.12), o("cup_2", 0.45, -0.12)), out=["defer"])
I("grab the bowl, the one I just rinsed", pick(O("bowl"), un=["rinsed"]),
  scene=S(o("bowl_1", 0.45, 0.0)), out=["defer"], note="one bowl, but a reported word never executes")
I("pick up the cup, gently, it's kinda full", pick(O("cup"), un=["kinda full"]),
  scene=S(o("cup_1", 0.45, 0.0)), out=["defer"], note="'kinda full' is a warning the program cannot carry")
I("um the glass that's, like, almost tipping over", pick(O("glass"), un=["almost tipping over"]))

sec("heldout", "verb", "spoken")
I("go grab the sponge and, uh, drop it in the sink", pick(O("sponge")), place(HELD, in_(O("sink"))),
  scene=S(o("sponge_1", 0.4, 0.2), o("cup_1", 0.4, -0.05), o("sink_1", 0.65, -0.2, **sink)), out=["sponge_1", "sink_1"])

sec("heldout", "politeness", "spoken")
I("go ahead and grab the towel for me, thanks", pick(O("towel")),
  scene=S(o("towel_1", 0.45, 0.12, size=(0.2, 0.1, 0.03)), o("sponge_1", 0.45, -0.12)), out=["towel_1"])
I("thanks, now could you set the bowl on the plate", put(O("bowl"), on(O("plate"))),
  scene=S(o("bowl_1", 0.4, 0.15), o("plate_1", 0.62, -0.15)), out=["bowl_1", "plate_1"])

# --------------------------------------------------------------- typed
sec("heldout", "typo", "typed")
I("pick up teh bule mug", pick(O("mug", "blue")),
  scene=S(o("mug_1", 0.45, 0.12, "red"), o("mug_2", 0.45, -0.12, "blue")), out=["mug_2"])
I("put the spon in the cupp", put(O("spoon"), in_(O("cup"))),
  scene=S(o("spoon_1", 0.4, 0.15), o("cup_1", 0.62, -0.15)), out=["spoon_1", "cup_1"])
I("grab the lefmost bannana", pick(O("banana"), af=["leftmost"]),
  scene=S(*row("banana", 2, y0=0.2, dy=-0.35), cam=False), out=["banana_1"])
I("can u move the oragne to the tray thx", put(O("orange"), on(O("tray"))),
  scene=S(o("orange_1", 0.4, 0.15, "orange"), o("tray_1", 0.62, -0.15)), out=["orange_1", "tray_1"])
I("grab the thrid cup frm the left", pick(O("cup"), af=[("leftmost", 3)]),
  scene=S(*row("cup", 5, dy=-0.12), cam=False), out=["cup_3"])
I("the bowl closest to teh stove pls", pick(O("bowl"), closest(O("stove"))),
  scene=S(o("stove_1", 0.65, 0.3, graspable=False), o("bowl_1", 0.4, 0.28), o("bowl_2", 0.4, -0.25)), out=["bowl_1"])
I("put the yelow cup behnd the plate", put(O("cup", "yellow"), behind(O("plate"))),
  scene=S(o("cup_1", 0.35, 0.2, "yellow"), o("cup_2", 0.35, 0.0, "red"), o("plate_1", 0.55, -0.15)),
  out=["cup_1", "defer"], note="behind the plate: robot and camera views give opposite spots")
I("grab the mug thats not whtie", pick(O("mug", ex=[X("white")])),
  scene=S(o("mug_1", 0.45, 0.12, "white"), o("mug_2", 0.45, -0.12, "green")), out=["mug_2"])
I("pick the smalest blok", pick(O("block"), af=["smallest"]),
  scene=S(o("block_1", 0.45, 0.2, size=(0.06, 0.06, 0.06)), o("block_2", 0.45, 0.0, size=(0.035, 0.035, 0.035)),
          o("block_3", 0.45, -0.2, size=(0.08, 0.08, 0.08))), out=["block_2"])
I("put both lemmons in the bwl", pick(O("lemon", n=2)), place(HELD, in_(O("bowl"))),
  scene=S(o("lemon_1", 0.4, 0.2), o("lemon_2", 0.4, 0.0), o("bowl_1", 0.65, -0.15)),
  out=[["lemon_1", "lemon_2"], "bowl_1"] * 2)
I("opn the microwve", err=True, cls="verb-unsupported")

sec("heldout", "pronoun", "typed")
I("drop teh thing ur holding into the basket", place(HELD, in_(O("basket"))),
  scene=S(o("lemon_1", 0.3, 0.0, z=0.3), o("basket_1", 0.6, 0.1), o("bowl_1", 0.55, -0.2), held="lemon_1"),
  out=["basket_1"])
I("now set it down on whichever plate is on the left", place(HELD, on(O("plate")), af=["leftmost"]),
  scene=S(o("apple_1", 0.3, 0.0, z=0.3), *row("plate", 2, x=0.62, y0=0.22, dy=-0.44), held="apple_1", cam=False),
  out=["plate_1"])
I("put whats in ur gripper on the tray", place(HELD, on(O("tray"))), scene=S(*held_cup, held="cup_1"),
  out=["tray_1"])

sec("heldout", "superlative", "typed")
I("mug on teh left, pls put it on the coaster", pick(O("mug"), af=["leftmost"]), place(HELD, on(O("coaster"))),
  scene=S(*row("mug", 2, x=0.4, y0=0.2, dy=-0.3), o("coaster_1", 0.65, -0.25, size=(0.1, 0.1, 0.01), receptacle=True),
          cam=False), out=["mug_1", "coaster_1"])

sec("heldout", "unparsed", "typed")
I("get me the mug w the crack down the side", pick(O("mug"), un=["crack down the side"]),
  scene=S(o("mug_1", 0.45, 0.12), o("mug_2", 0.45, -0.12)), out=["defer"])
I("grab the plate thats still a bit greasy", pick(O("plate"), un=["still a bit greasy"]))

sec("heldout", "plural", "typed")
I("the 2 blue blocks -> box", pick(O("block", "blue", n=2)), place(HELD, in_(O("box"))),
  scene=S(o("block_1", 0.4, 0.2, "blue"), o("block_2", 0.4, 0.05, "red"), o("block_3", 0.4, -0.1, "blue"),
          o("box_1", 0.65, -0.2, size=(0.2, 0.2, 0.1))), out=[["block_1", "block_3"], "box_1"] * 2,
  note="'->' = into")

sec("heldout", "coordination", "typed")
I("put the soup n the cracker box in the basket", put(O("soup"), in_(O("basket"))), put(O("cracker box"), in_(O("basket"))),
  scene=S(o("soup_1", 0.4, 0.2), o("cracker-box_1", 0.4, 0.0), o("basket_1", 0.65, -0.2, size=(0.35, 0.3, 0.15))),
  out=["soup_1", "basket_1", "cracker-box_1", "basket_1"])

sec("heldout", "politeness", "typed")
I("hey robot, help me put the glass on the tray real quick", put(O("glass"), on(O("tray"))),
  scene=S(o("glass_1", 0.4, 0.15), o("tray_1", 0.62, -0.15)), out=["glass_1", "tray_1"])
I("would you please place the marker in the cup", put(O("marker"), in_(O("cup"))))

sec("heldout", "cue-scope", "typed")
I("frm my view, take the leftmost apple and drop it in the bowl",
  pick(O("apple"), af=["leftmost"], cue="user"), place(HELD, in_(O("bowl")), cue="user"),
  scene=S(*row("apple", 3, x=0.35), o("bowl_1", 0.7, 0.0)), out=["apple_3", "bowl_1"],
  note="no user pose: my view = camera: left = -y")

sec("heldout", "frame-conflict", "typed")
I("take the leftmost can, from where you stand and from the camera's view",
  pick(O("can"), af=["leftmost"], conflict=["robot", "camera"]), scene=S(*row("can", 3)), out=["defer"])
