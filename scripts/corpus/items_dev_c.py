"""Dev split, part C: verbs, pronouns, cue scope, frame conflicts, comparatives, multi-word names,
politeness, typos, unsupported actions, words without a slot."""
# flake8: noqa
from build import I, sec
from kit import *

# --------------------------------------------------------------- verbs
sec("dev", "verb", "crowd")
I("lift the green apple", pick(O("apple", "green")),
  scene=S(o("apple_1", 0.4, 0.1, "green"), o("apple_2", 0.5, -0.1, "red")), out=["apple_1"])
I("grab the banana", pick(O("banana")), scene=S(o("banana_1", 0.4, 0.1), o("apple_1", 0.5, -0.1)), out=["banana_1"])
I("fetch the red mug", pick(O("mug", "red")))
I("bring me the lemon", pick(O("lemon")), scene=S(o("lemon_1", 0.45, 0.0), o("lime_1", 0.45, 0.2)), out=["lemon_1"])
I("hand me the blue cup", pick(O("cup", "blue")),
  scene=S(o("cup_1", 0.4, 0.1, "blue"), o("cup_2", 0.5, -0.1, "red")), out=["cup_1"])
I("get the carrot", pick(O("carrot")))
I("set the cup on the plate", put(O("cup"), on(O("plate"))),
  scene=S(o("cup_1", 0.4, 0.15), o("plate_1", 0.55, -0.15)), out=["cup_1", "plate_1"])
I("drop the lemon in the bowl", put(O("lemon"), in_(O("bowl"))),
  scene=S(o("lemon_1", 0.4, 0.15), o("bowl_1", 0.55, -0.15)), out=["lemon_1", "bowl_1"])
I("slide the plate to the left of the bowl", put(O("plate"), left(O("bowl"))),
  scene=S(o("plate_1", 0.4, -0.25), o("bowl_1", 0.55, 0.0), cam=False), out=["plate_1", "bowl_1"])
I("stack the red block on the blue block", put(O("block", "red"), on(O("block", "blue"))),
  scene=S(o("block_1", 0.4, 0.15, "red"), o("block_2", 0.5, -0.15, "blue"), o("block_3", 0.6, 0.0, "green")),
  out=["block_1", "block_2"])
I("move the mug next to the bowl", put(O("mug"), nxt(O("bowl"))),
  scene=S(o("mug_1", 0.4, 0.2), o("bowl_1", 0.55, -0.2)), out=["mug_1", "bowl_1"])
I("go to the red block and pick it up", pick(O("block", "red")),
  scene=S(o("block_1", 0.4, 0.15, "red"), o("block_2", 0.5, -0.15, "blue")), out=["block_1"])
I("take the apple and drop it into the basket", pick(O("apple")), place(HELD, in_(O("basket"))),
  scene=S(o("apple_1", 0.4, 0.15), o("basket_1", 0.6, -0.2)), out=["apple_1", "basket_1"])
I("lift the bowl and set it down on the tray", pick(O("bowl")), place(HELD, on(O("tray"))))
I("grab the orange and put it next to the banana", pick(O("orange")), place(HELD, nxt(O("banana"))),
  scene=S(o("orange_1", 0.4, 0.15, "orange"), o("banana_1", 0.6, -0.2)), out=["orange_1", "banana_1"])

sec("dev", "verb-unsupported", "benchmark-paraphrase")
I("open the top drawer of the cabinet", err=True,
  scene=S(*[o("cabinet_1", 0.6, -0.2, graspable=False)]), out=["defer"])
I("turn on the stove", err=True, scene=S(o("stove_1", 0.6, 0.0, graspable=False)), out=["defer"])
I("turn on the stove and put the moka pot on it", err=True,
  note="'it' = the stove, which an anchor cannot point back to; the first clause has no action")
I("close the microwave", err=True)
I("wipe the table", err=True, scene=S(o("sponge_1", 0.4, 0.1)), out=["defer"])
I("push the plate to the front of the stove", err=True)
I("pour the milk into the bowl", err=True, note="pouring is not pick and place")
I("put the black bowl in the bottom drawer of the cabinet and close it",
  put(O("bowl", "black"), in_(O("drawer", part="bottom drawer", of=O("cabinet")))), top=["close it"])
I("put the yellow and white mug in the microwave and close it",
  put(O("mug", "yellow and white"), in_(O("microwave"))), top=["close it"])
I("open the middle drawer and put the bowl inside", err=True,
  note="'inside' = in the drawer just opened: no representable destination")
I("knock over the red cup", err=True, scene=S(o("cup_1", 0.5, 0.0, "red")), out=["defer"])
I("put the bowl on the plate and then turn off the stove", put(O("bowl"), on(O("plate"))),
  top=["turn off the stove"])

# --------------------------------------------------------------- pronouns / held
sec("dev", "pronoun", "crowd")
held_cup = [o("cup_1", 0.3, 0.0, z=0.3), o("plate_1", 0.55, 0.15), o("bowl_1", 0.55, -0.15)]
I("place the grasped object in the bowl", place(HELD, in_(O("bowl"))),
  scene=S(*held_cup, held="cup_1"), out=["bowl_1"])
I("put the one you are holding on the plate", place(HELD, on(O("plate"))),
  scene=S(*held_cup, held="cup_1"), out=["plate_1"])
I("put it on the plate", place(HELD, on(O("plate"))), scene=S(*held_cup, held="cup_1"), out=["plate_1"])
I("place the grasped object in the drawer", place(HELD, in_(O("drawer"))))
I("drop what you're holding into the bowl", place(HELD, in_(O("bowl"))),
  scene=S(*held_cup, held="cup_1"), out=["bowl_1"])
I("put the thing in your gripper next to the plate", place(HELD, nxt(O("plate"))),
  scene=S(*held_cup, held="cup_1"), out=["plate_1"])
I("set it down left of the bowl from your side", place(HELD, left(O("bowl")), cue="robot"),
  scene=S(*held_cup, held="cup_1"), out=["bowl_1"])
I("grab the pear and put it in the basket", pick(O("pear")), place(HELD, in_(O("basket"))))

# --------------------------------------------------------------- cue scope
sec("dev", "cue-scope", "crowd")
I("From the camera view, pick the cup left of the bowl and put it on the plate",
  pick(O("cup"), left(O("bowl")), cue="camera"), place(HELD, on(O("plate")), cue="camera"),
  scene=S(o("bowl_1", 0.5, 0.0), o("cup_1", 0.5, 0.15), o("cup_2", 0.5, -0.15), o("plate_1", 0.7, 0.3)),
  out=["cup_2", "plate_1"], note="camera left = robot right (-y)")
I("from my side, take the left apple and put it in the bowl",
  pick(O("apple"), af=["leftmost"], cue="user"), place(HELD, in_(O("bowl")), cue="user"),
  scene=S(*row("apple", 2), o("bowl_1", 0.7, 0.0)), out=["apple_2", "bowl_1"])
I("from the robot's perspective, put the cup to the right of the plate",
  put(O("cup"), right(O("plate")), cue="robot"),
  scene=S(o("cup_1", 0.4, 0.2), o("plate_1", 0.6, 0.0)), out=["cup_1", "plate_1"])
I("as seen from the camera, grab the rightmost mug and place it behind the bowl",
  pick(O("mug"), af=["rightmost"], cue="camera"), place(HELD, behind(O("bowl")), cue="camera"),
  scene=S(*row("mug", 3), o("bowl_1", 0.7, 0.0)), out=["mug_1", "bowl_1"],
  note="camera right = +y: mug_1")
I("using your left and right, pick the left block, then put it on the right plate",
  pick(O("block"), af=["leftmost"], cue="robot"), place(HELD, on(O("plate")), af=["rightmost"], cue="robot"))
I("from where I'm standing, pick the cup in front of the bowl",
  pick(O("cup"), front(O("bowl")), cue="user"),
  scene=S(o("bowl_1", 0.5, 0.0), o("cup_1", 0.35, 0.0), o("cup_2", 0.65, 0.0)), out=["cup_2"],
  note="user = camera across the table: in front = nearer the camera (+x)")

sec("dev", "frame-conflict", "crowd")
I("pick the cup on my left, from the robot's view", pick(O("cup"), af=["leftmost"], conflict=["user", "robot"]),
  scene=S(*row("cup", 2)), out=["defer"])
I("take the mug to your left, from my point of view", pick(O("mug"), af=["leftmost"], conflict=["robot", "user"]),
  scene=S(*row("mug", 2)), out=["defer"])
I("from the camera's view, grab the block on your right", pick(O("block"), af=["rightmost"], conflict=["camera", "robot"]))
I("grab the apple on my right from your perspective", pick(O("apple"), af=["rightmost"], conflict=["user", "robot"]),
  scene=S(*row("apple", 3)), out=["defer"])

# --------------------------------------------------------------- comparatives
sec("dev", "comparative", "crowd")
two_bowls = [o("bowl_1", 0.45, 0.15, size=(0.1, 0.1, 0.05)), o("bowl_2", 0.45, -0.15, size=(0.18, 0.18, 0.07))]
I("pick the bigger of the two bowls", pick(O("bowl"), af=["largest"]), scene=S(*two_bowls), out=["bowl_2"])
I("grab the smaller bowl", pick(O("bowl"), af=["smallest"]), scene=S(*two_bowls), out=["bowl_1"])
I("take the taller bottle", pick(O("bottle"), af=["tallest"]),
  scene=S(o("bottle_1", 0.45, 0.1, size=(0.07, 0.07, 0.2)), o("bottle_2", 0.45, -0.1, size=(0.07, 0.07, 0.28))),
  out=["bottle_2"])
I("pick up the bowl that is bigger than the plate", pick(O("bowl"), A("larger_than", O("plate"))),
  scene=S(*two_bowls, o("plate_1", 0.65, 0.0)), out=["bowl_2"],
  note="volumes: bowl_1 0.5 l, plate 0.8 l, bowl_2 2.3 l")
I("get the cup that's shorter than the mug", pick(O("cup"), A("shorter_than", O("mug"))),
  scene=S(o("cup_1", 0.4, 0.2, size=(0.08, 0.08, 0.14)), o("cup_2", 0.4, -0.1, size=(0.08, 0.08, 0.07)),
          o("mug_1", 0.6, 0.0, size=(0.09, 0.09, 0.1))), out=["cup_2"])
I("the shorter of the two candles, pick it", pick(O("candle"), af=["shortest"]))
I("put the smaller apple in the bigger bowl", put(O("apple"), in_(O("bowl")), af=["smallest"], daf=["largest"]))
I("grab the box that is taller than the can", pick(O("box"), A("taller_than", O("can"))))
I("pick the block smaller than the green cube", pick(O("block"), A("smaller_than", O("cube", "green"))))

# --------------------------------------------------------------- multi-word names
sec("dev", "multiword", "crowd")
I("pick up the salt shaker", pick(O("salt shaker")),
  scene=S(o("salt-shaker_1", 0.45, 0.1), o("pepper-shaker_1", 0.45, -0.1)), out=["salt-shaker_1"])
I("pick up the pepper shaker", pick(O("pepper shaker")),
  scene=S(o("pepper-shaker_1", 0.45, 0.1), o("bell-pepper_1", 0.45, -0.1, "red")), out=["pepper-shaker_1"])
I("grab the red bell pepper", pick(O("bell pepper", "red")),
  scene=S(o("bell-pepper_1", 0.45, 0.1, "red"), o("bell-pepper_2", 0.45, -0.1, "green")), out=["bell-pepper_1"])
I("take the sauce", pick(O("sauce")),
  scene=S(o("bbq-sauce_1", 0.45, 0.1), o("tomato-sauce_1", 0.45, -0.1)), out=["defer"],
  note="head-noun match on two different sauces")
I("pick the soup", pick(O("soup")), scene=S(o("alphabet-soup_1", 0.45, 0.1), o("butter_1", 0.45, -0.1)),
  out=["alphabet-soup_1"], note="head of a more specific unique label: full match")
I("put the soda can in the bin", put(O("soda can"), in_(O("bin"))))
I("put the cracker box next to the toy car", put(O("cracker box"), nxt(O("toy car"))))
I("pick up the frying pan and put it on the stove", pick(O("frying pan")), place(HELD, on(O("stove"))))
I("put the orange juice next to the milk", put(O("orange juice"), nxt(O("milk"))),
  scene=S(o("orange-juice_1", 0.4, 0.2), o("milk_1", 0.55, -0.15), o("orange_1", 0.45, 0.0, "orange")),
  out=["orange-juice_1", "milk_1"])
I("grab the bbq sauce, not the ketchup", pick(O("bbq sauce", ex=[O("ketchup")])))
I("put the moka pot on the stove", put(O("moka pot"), on(O("stove"))),
  scene=S(o("moka-pot_1", 0.4, 0.2), o("stove_1", 0.6, -0.1)), out=["moka-pot_1", "stove_1"])

# --------------------------------------------------------------- politeness, fillers
sec("dev", "politeness", "spoken")
I("could you please carefully put the cup on the plate for me, thanks", put(O("cup"), on(O("plate"))),
  scene=S(o("cup_1", 0.4, 0.2), o("plate_1", 0.55, -0.1)), out=["cup_1", "plate_1"])
I("please grab the apple", pick(O("apple")))
I("would you mind picking up the green block", pick(O("block", "green")),
  scene=S(o("block_1", 0.4, 0.1, "green"), o("block_2", 0.5, -0.1, "red")), out=["block_1"])
I("now gently place the bowl in the sink, thank you", put(O("bowl"), in_(O("sink"))))
I("can you quickly hand me the mug", pick(O("mug")))
I("ok so uh the cup. the blue one", pick(O("cup", "blue")),
  scene=S(o("cup_1", 0.4, 0.1, "blue"), o("cup_2", 0.5, -0.1, "red")), out=["cup_1"])
I("that thing next to the bowl, grab it", pick(O("object"), nxt(O("bowl"))),
  scene=S(o("bowl_1", 0.5, 0.0), o("lemon_1", 0.5, 0.12), o("apple_1", 0.3, -0.35)), out=["lemon_1"])
I("hmm, the banana, yeah pick that up", pick(O("banana")))
I("the red one. put it in the basket", pick(O("object", "red")), place(HELD, in_(O("basket"))))

# --------------------------------------------------------------- typos
sec("dev", "typo", "typed")
I("pik up the red cupp", pick(O("cup", "red")),
  scene=S(o("cup_1", 0.4, 0.1, "red"), o("cup_2", 0.5, -0.1, "blue")), out=["cup_1"])
I("put the bananna in the bwol", put(O("banana"), in_(O("bowl"))))
I("place teh apple on the plate", put(O("apple"), on(O("plate"))),
  scene=S(o("apple_1", 0.4, 0.1), o("plate_1", 0.55, -0.15)), out=["apple_1", "plate_1"])
I("grab the leftmost mugg", pick(O("mug"), af=["leftmost"]))
I("pick the yelow block", pick(O("block", "yellow")),
  scene=S(o("block_1", 0.4, 0.1, "yellow"), o("block_2", 0.5, -0.1, "blue")), out=["block_1"])
I("put the lemmon next to the plate", put(O("lemon"), nxt(O("plate"))))

# --------------------------------------------------------------- words without a slot
sec("dev", "unparsed", "crowd")
cups_ud = [o("cup_1", 0.45, 0.12, "white"), o("cup_2", 0.45, -0.12, "white")]
I("the mug on the far left, the one with the handle facing me", pick(O("mug"), af=["leftmost"], un=["handle facing me"]),
  scene=S(*row("mug", 2), cam=False), out=["defer"], note="the handle clause is not represented: clarify")
I("pick up the upside down cup", pick(O("cup"), un=["upside down"]), scene=S(*cups_ud), out=["defer"])
I("grab the dirty plate", pick(O("plate"), un=["dirty"]))
I("take the chipped mug", pick(O("mug"), un=["chipped"]), scene=S(o("mug_1", 0.45, 0.0)), out=["defer"],
  note="a single mug, but an unparsed word never executes")
I("pick the cup that's halfway off the edge", pick(O("cup"), un=["halfway off the edge"]))
I("put the empty bowl on the tray", put(O("bowl"), on(O("tray")), un=["empty"]))
I("get me the cup with a straw in it", pick(O("cup"), un=["straw in it"]))
I("pick up the striped block", pick(O("block"), un=["striped"]))
I("grab the shiny spoon", pick(O("spoon"), un=["shiny"]), scene=S(o("spoon_1", 0.4, 0.1), o("spoon_2", 0.5, -0.1)),
  out=["defer"])
I("take the half-eaten apple", pick(O("apple"), un=["half-eaten"]))
I("put the cup on the plate that has crumbs on it", put(O("cup"), on(O("plate")), dun=["crumbs on it"]))
I("pick up the bowl I just used", pick(O("bowl"), un=["used"]))
