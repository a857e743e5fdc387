"""Test split, part B (held out): typed verbs and pronouns, spoken cue scope, typed frame
conflicts, spoken comparatives, other multi-word names, unsupported actions in the crowd
voice, spoken attributes, typed relations, LIBERO-style tasks from other scenes."""
# flake8: noqa
from build import I, sec
from kit import *

# --------------------------------------------------------------- verbs, typed
sec("test", "verb", "typed")
I("fetch me the yellow sponge", pick(O("sponge", "yellow")),
  scene=S(o("sponge_1", 0.45, 0.1, "yellow"), o("sponge_2", 0.45, -0.1, "green")), out=["sponge_1"])
I("lift up the lid", pick(O("lid")))
I("grab the peach n drop it in the bowl", pick(O("peach")), place(HELD, in_(O("bowl"))),
  scene=S(o("peach_1", 0.4, 0.15), o("bowl_1", 0.6, -0.15)), out=["peach_1", "bowl_1"])
I("slide the book next to the laptop", put(O("book"), nxt(O("laptop"))))
I("set the glass down on the coaster", put(O("glass"), on(O("coaster"))),
  scene=S(o("glass_1", 0.4, 0.15), o("coaster_1", 0.6, -0.1, size=(0.1, 0.1, 0.01), receptacle=True)),
  out=["glass_1", "coaster_1"])
I("move the potato onto the cutting board", put(O("potato"), on(O("cutting board"))))
I("stack the green cube on top of the red cube", put(O("cube", "green"), on(O("cube", "red"))),
  scene=S(o("cube_1", 0.4, 0.15, "green"), o("cube_2", 0.5, -0.15, "red"), o("cube_3", 0.6, 0.1, "blue")),
  out=["cube_1", "cube_2"])
I("walk over to the blue block and grab it", pick(O("block", "blue")),
  scene=S(o("block_1", 0.4, 0.15, "red"), o("block_2", 0.5, -0.15, "blue")), out=["block_2"],
  note="'walk over to ... and grab it' = one pick")
I("take the carrot out of the bowl", pick(O("carrot"), in_(O("bowl"))))
I("give me the red marker", pick(O("marker", "red")),
  scene=S(o("marker_1", 0.45, 0.1, "red"), o("marker_2", 0.45, -0.1, "black")), out=["marker_1"])
I("pick it up and put it in the box", err=True, note="'it' with nothing before it and nothing held")

sec("test", "verb-unsupported", "crowd")
I("open the drawer", err=True)
I("close the top drawer of the cabinet", err=True, scene=S(*[o("cabinet_1", 0.6, -0.2, graspable=False)]),
  out=["defer"])
I("turn off the faucet", err=True)
I("push the red block towards the wall", err=True, scene=S(o("block_1", 0.5, 0.0, "red")), out=["defer"])
I("fold the towel", err=True)
I("pour some water into the cup", err=True)
I("flip the pancake", err=True)
I("put the pot on the stove and turn it on", put(O("pot"), on(O("stove"))), top=["turn it on"])
I("rotate the mug so the handle faces left", err=True, scene=S(o("mug_1", 0.5, 0.0)), out=["defer"])
I("pick up the bowl and wash it", pick(O("bowl")), top=["wash it"])

# --------------------------------------------------------------- pronouns, typed
sec("test", "pronoun", "typed")
held_apple = [o("apple_1", 0.3, 0.0, z=0.3), o("plate_1", 0.55, 0.15), o("bowl_1", 0.55, -0.15)]
I("put the thing ur holding on the plate", place(HELD, on(O("plate"))),
  scene=S(*held_apple, held="apple_1"), out=["plate_1"])
I("drop the held object into the bowl", place(HELD, in_(O("bowl"))),
  scene=S(*held_apple, held="apple_1"), out=["bowl_1"])
I("place it to the right of the bowl from ur view", place(HELD, right(O("bowl")), cue="robot"),
  scene=S(*held_apple, held="apple_1"), out=["bowl_1"])
I("now put the object in the gripper on the tray", place(HELD, on(O("tray"))))
I("pick up the lime and then set it next to the lemon", pick(O("lime")), place(HELD, nxt(O("lemon"))),
  scene=S(o("lime_1", 0.4, 0.2), o("lemon_1", 0.6, -0.15)), out=["lime_1", "lemon_1"])

# --------------------------------------------------------------- cue scope, spoken
sec("test", "cue-scope", "spoken")
I("okay from where I'm sitting, the left cup goes on the plate", put(O("cup"), on(O("plate")), af=["leftmost"],
                                                                    cue="user"),
  scene=S(*row("cup", 2), o("plate_1", 0.7, 0.0), user=True), out=["cup_2", "plate_1"],
  note="user across the table: user left = -y")
I("from your side, grab the rightmost can and put it behind the box",
  pick(O("can"), af=["rightmost"], cue="robot"), place(HELD, behind(O("box")), cue="robot"),
  scene=S(*row("can", 3, x=0.35), o("box_1", 0.55, 0.3)), out=["can_3", "box_1"])
I("so, camera view, take the block in front of the mug", pick(O("block"), front(O("mug")), cue="camera"),
  scene=S(o("mug_1", 0.5, 0.0), o("block_1", 0.36, 0.0), o("block_2", 0.64, 0.0)), out=["block_2"],
  note="camera across the table: in front = +x")
I("from my view put the lemon left of the plate and the lime right of it",
  put(O("lemon"), left(O("plate")), cue="user"), pick(O("lime"), cue="user"), place(HELD, right(DEST), cue="user"))

# --------------------------------------------------------------- frame conflicts, typed
sec("test", "frame-conflict", "typed")
I("grab the mug on my right from the robots view", pick(O("mug"), af=["rightmost"], conflict=["user", "robot"]),
  scene=S(*row("mug", 2)), out=["defer"])
I("pick the cup on your left from the camera view", pick(O("cup"), af=["leftmost"], conflict=["robot", "camera"]),
  scene=S(*row("cup", 3)), out=["defer"])
I("take the block left of the bowl, my left, from your perspective",
  pick(O("block"), left(O("bowl")), conflict=["user", "robot"]),
  scene=S(o("bowl_1", 0.5, 0.0), o("block_1", 0.5, 0.15), o("block_2", 0.5, -0.15)), out=["defer"])

# --------------------------------------------------------------- comparatives, spoken
sec("test", "comparative", "spoken")
I("the bigger one of those two mugs, grab it", pick(O("mug"), af=["largest"]),
  scene=S(o("mug_1", 0.45, 0.15, size=(0.12, 0.12, 0.13)), o("mug_2", 0.45, -0.15, size=(0.08, 0.08, 0.09))),
  out=["mug_1"])
I("uh the smaller plate, put the apple on that", pick(O("apple")), place(HELD, on(O("plate")), af=["smallest"]),
  note="the destination's size superlative")
I("get the bottle that's taller than the can", pick(O("bottle"), A("taller_than", O("can"))),
  scene=S(o("bottle_1", 0.4, 0.2, size=(0.07, 0.07, 0.1)), o("bottle_2", 0.4, -0.2, size=(0.07, 0.07, 0.25)),
          o("can_1", 0.6, 0.0)), out=["bottle_2"])
I("pick the box that is smaller than the basket", pick(O("box"), A("smaller_than", O("basket"))))
I("the shorter of the two vases", pick(O("vase"), af=["shortest"]),
  scene=S(o("vase_1", 0.45, 0.15, size=(0.1, 0.1, 0.3)), o("vase_2", 0.45, -0.15, size=(0.1, 0.1, 0.18))),
  out=["vase_2"])

# --------------------------------------------------------------- multi-word names, typed / crowd
sec("test", "multiword", "typed")
I("grab the ketchup bottle", pick(O("ketchup bottle")))
I("put the soup can on the shelf", put(O("soup can"), on(O("shelf"))))
I("pick up the bbq sauce pls", pick(O("bbq sauce")),
  scene=S(o("bbq-sauce_1", 0.45, 0.1), o("ketchup_1", 0.45, -0.1)), out=["bbq-sauce_1"])
I("place the salt shaker next to the pepper shaker", put(O("salt shaker"), nxt(O("pepper shaker"))),
  scene=S(o("salt-shaker_1", 0.4, 0.2), o("pepper-shaker_1", 0.55, -0.15), o("salt-shaker_2", 0.35, -0.3)),
  out=["defer"], note="two salt shakers")
I("pick the orange juice", pick(O("orange juice")),
  scene=S(o("orange-juice_1", 0.45, 0.15), o("orange_1", 0.45, -0.1, "orange")), out=["orange-juice_1"])

sec("test", "multiword", "crowd")
I("take the tennis ball", pick(O("tennis ball")))
I("put the coffee mug next to the french press", put(O("coffee mug"), nxt(O("french press"))))
I("pick up the toy car", pick(O("toy car")),
  scene=S(o("toy-car_1", 0.45, 0.1), o("toy-truck_1", 0.45, -0.1)), out=["toy-car_1"])
I("grab the sauce", pick(O("sauce")), scene=S(o("bbq-sauce_1", 0.45, 0.1), o("milk_1", 0.45, -0.1)),
  out=["bbq-sauce_1"], note="one sauce: the head of a unique specific label")
I("pick the pepper", pick(O("pepper")),
  scene=S(o("pepper-shaker_1", 0.45, 0.1), o("bell-pepper_1", 0.45, -0.1, "green")), out=["bell-pepper_1"],
  note="'pepper shaker' is not a pepper")

# --------------------------------------------------------------- attributes, spoken
sec("test", "attribute", "spoken")
I("the yellow one, grab that", pick(O("object", "yellow")),
  scene=S(o("block_1", 0.4, 0.2, "red"), o("block_2", 0.4, 0.0, "yellow"), o("cup_1", 0.4, -0.2, "blue")),
  out=["block_2"])
I("uh the pink cup", pick(O("cup", "pink")),
  scene=S(o("cup_1", 0.45, 0.12, "pink"), o("cup_2", 0.45, -0.12, "white")), out=["cup_1"])
I("grab the wooden block, the big one", pick(O("block", s="large", m="wood")))
I("the white bowl. not the black one", pick(O("bowl", "white", ex=[X("black")])),
  scene=S(o("bowl_1", 0.45, 0.12, "white"), o("bowl_2", 0.45, -0.12, "black")), out=["bowl_1"])
I("get the green bowl", pick(O("bowl", "green")),
  scene=S(o("bowl_1", 0.45, 0.12, "blue"), o("bowl_2", 0.45, -0.12, "white")), out=["defer"],
  note="no green bowl")

# --------------------------------------------------------------- relations, typed
sec("test", "relation", "typed")
I("grab the cup right of the plate frm the robots view", pick(O("cup"), right(O("plate")), cue="robot"),
  scene=S(o("plate_1", 0.5, 0.0), o("cup_1", 0.5, 0.17), o("cup_2", 0.5, -0.17)), out=["cup_2"])
I("pick the apple btwn the bowl and the mug", pick(O("apple"), *between(O("bowl"), O("mug"))),
  scene=S(o("bowl_1", 0.5, 0.25), o("mug_1", 0.5, -0.15), o("apple_1", 0.5, 0.05), o("apple_2", 0.3, -0.35)),
  out=["apple_1"])
I("get the fork next to the knife", pick(O("fork"), nxt(O("knife"))),
  scene=S(o("knife_1", 0.5, 0.2), o("fork_1", 0.5, 0.27), o("fork_2", 0.5, -0.25)), out=["fork_1"])
I("take the pear near the blue bowl", pick(O("pear"), near(O("bowl", "blue"))),
  scene=S(o("bowl_1", 0.45, 0.25, "blue"), o("bowl_2", 0.45, -0.25, "red"), o("pear_1", 0.6, 0.25),
          o("pear_2", 0.6, -0.25)), out=["pear_1"])
I("pick up the block on top of the book", pick(O("block"), on(O("book"))),
  scene=S(o("book_1", 0.5, 0.1), o("block_1", 0.5, 0.1, z=0.055), o("block_2", 0.4, -0.2)), out=["block_1"])
I("grab the mug behind the bowl", pick(O("mug"), behind(O("bowl"))),
  scene=S(o("bowl_1", 0.5, 0.0), o("mug_1", 0.66, 0.0), o("mug_2", 0.34, 0.0)), out=["defer"],
  note="behind: robot and camera views disagree")

# --------------------------------------------------------------- plain tasks from other scenes
sec("test", "plain", "benchmark-paraphrase")
I("place the book in the caddy's left compartment", put(O("book"), in_(O("compartment", part="left compartment",
                                                                          of=O("caddy")))),
  scene=S(o("book_1", 0.4, 0.2), o("caddy_1", 0.6, -0.15, size=(0.3, 0.5, 0.1), graspable=False),
          o("compartment_1", 0.6, -0.03, size=(0.3, 0.24, 0.1), part="left compartment", part_of="caddy_1",
            graspable=False, receptacle=True),
          o("compartment_2", 0.6, -0.27, size=(0.3, 0.24, 0.1), part="right compartment", part_of="caddy_1",
            graspable=False, receptacle=True)),
  out=["book_1", "compartment_1"], cls="part")
I("pick up the book and put it on the shelf", pick(O("book")), place(HELD, on(O("shelf"))))
I("put the red mug on the plate", put(O("mug", "red"), on(O("plate"))),
  scene=S(o("mug_1", 0.4, 0.2, "red"), o("mug_2", 0.4, 0.0, "white"), o("plate_1", 0.65, -0.2)),
  out=["mug_1", "plate_1"])
I("stack the left bowl on the right bowl", pick(O("bowl"), af=["leftmost"]), place(HELD, on(O("bowl")), af=["rightmost"]),
  scene=S(*row("bowl", 2, y0=0.15, dy=-0.3), cam=False), out=["bowl_1", "bowl_2"])
I("put the black bowl on top of the cabinet", put(O("bowl", "black"), on(O("cabinet"))),
  scene=S(o("bowl_1", 0.4, 0.2, "black"), o("cabinet_1", 0.6, -0.25, graspable=False)),
  out=["bowl_1", "cabinet_1"])
I("pick up the ketchup and place it in the tray", pick(O("ketchup")), place(HELD, in_(O("tray"))))
I("put the frying pan on the cabinet shelf", put(O("frying pan"), on(O("cabinet shelf"))), note="a name as said")
I("put the white bowl on the plate", put(O("bowl", "white"), on(O("plate"))),
  scene=S(o("bowl_1", 0.4, 0.2, "black"), o("bowl_2", 0.4, -0.05, "white"), o("plate_1", 0.65, -0.2)),
  out=["bowl_2", "plate_1"])
I("pick up the alphabet soup and place it on the basket", pick(O("alphabet soup")), place(HELD, on(O("basket"))),
  note="'on the basket' as said")
I("put the chocolate pudding in the tray", put(O("chocolate pudding"), in_(O("tray"))))
I("put the wine bottle on the wine rack", put(O("wine bottle"), on(O("wine rack"))),
  scene=S(o("wine-bottle_1", 0.4, 0.2), o("wine-rack_1", 0.65, -0.2, size=(0.25, 0.15, 0.12), receptacle=True)),
  out=["wine-bottle_1", "wine-rack_1"])
I("put the yellow and white mug to the right of the plate", put(O("mug", "yellow and white"), right(O("plate"))))
I("pick up the cream cheese and put it in the bowl", pick(O("cream cheese")), place(HELD, in_(O("bowl"))),
  scene=S(o("cream-cheese_1", 0.4, 0.2), o("butter_1", 0.4, 0.0), o("bowl_1", 0.65, -0.2)),
  out=["cream-cheese_1", "bowl_1"])
I("put both the cream cheese box and the butter in the basket", put(O("cream cheese box"), in_(O("basket"))),
  put(O("butter"), in_(O("basket"))), cls="coordination")
I("place the moka pot on the right burner of the stove",
  put(O("moka pot"), on(O("burner", part="right burner", of=O("stove")))), cls="part",
  scene=S(o("moka-pot_1", 0.35, 0.3), o("stove_1", 0.6, 0.0, graspable=False),
          o("burner_1", 0.6, 0.1, part="left burner", part_of="stove_1", z=0.055, graspable=False, receptacle=True),
          o("burner_2", 0.6, -0.1, part="right burner", part_of="stove_1", z=0.055, graspable=False, receptacle=True)),
  out=["moka-pot_1", "burner_2"])

# --------------------------------------------------------------- unparsed, typed / crowd
sec("test", "unparsed", "typed")
I("grab the cup w the broken handle", pick(O("cup"), un=["broken handle"]),
  scene=S(o("cup_1", 0.45, 0.12), o("cup_2", 0.45, -0.12)), out=["defer"])
I("pick the wet sponge", pick(O("sponge"), un=["wet"]), scene=S(o("sponge_1", 0.45, 0.0)), out=["defer"])
I("put the bowl sideways in the box", put(O("bowl"), in_(O("box")), dun=["sideways"]))
I("take the plate that's sticking out", pick(O("plate"), un=["sticking out"]))

sec("test", "unparsed", "crowd")
I("the mug whose handle points at the window, grab it", pick(O("mug"), un=["handle points at the window"]),
  scene=S(o("mug_1", 0.45, 0.12), o("mug_2", 0.45, -0.12)), out=["defer"])
I("pick up the cup I was drinking from", pick(O("cup"), un=["drinking from"]))
I("grab the ripe banana", pick(O("banana"), un=["ripe"]),
  scene=S(o("banana_1", 0.45, 0.12), o("banana_2", 0.45, -0.12)), out=["defer"])
I("put the lemon on the plate, the cracked one", put(O("lemon"), on(O("plate")), dun=["cracked"]))
I("take the bottle that fell over", pick(O("bottle"), un=["fell over"]))

# --------------------------------------------------------------- politeness, crowd
sec("test", "politeness", "crowd")
I("Please pick up the green apple. Thank you!", pick(O("apple", "green")),
  scene=S(o("apple_1", 0.45, 0.12, "green"), o("apple_2", 0.45, -0.12, "red")), out=["apple_1"])
I("Could you kindly put the spoon in the mug?", put(O("spoon"), in_(O("mug"))))
I("I'd like you to place the pear on the plate, please.", put(O("pear"), on(O("plate"))),
  scene=S(o("pear_1", 0.4, 0.2), o("plate_1", 0.6, -0.15)), out=["pear_1", "plate_1"])
I("If you could, gently set the glass on the tray.", put(O("glass"), on(O("tray"))))
