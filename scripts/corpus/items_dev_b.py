"""Dev split, part B: negation, exclusion, other, coordination, plurals, ellipsis, regions, parts."""
# flake8: noqa
from build import I, sec
from kit import *

# --------------------------------------------------------------- negation / exclusion
sec("dev", "negation", "crowd")
cups_rb = [o("cup_1", 0.45, 0.15, "red"), o("cup_2", 0.45, -0.15, "blue")]
I("take the cup, not the red one", pick(O("cup", ex=[X("red")])), scene=S(*cups_rb), out=["cup_2"])
I("not the red cup, the other one", pick(O("cup", ex=[O("cup", "red")])), scene=S(*cups_rb), out=["cup_2"],
  note="'the other one' contrasts with the excluded cup inside the same phrase: no 'other' flag")
I("any cup except the blue one", pick(O("cup", ex=[X("blue")])), scene=S(*cups_rb), out=["cup_1"])
I("pick up the fruit that isn't a lemon", pick(O("fruit", ex=[O("lemon")])))
I("grab the cup that is not in the bowl", pick(O("cup"), in_(O("bowl"), neg=True)),
  scene=S(o("bowl_1", 0.5, 0.2), o("cup_1", 0.5, 0.2, z=0.06, size=(0.06, 0.06, 0.08)), o("cup_2", 0.45, -0.15)),
  out=["cup_2"])
I("pick the apple that's not on the plate", pick(O("apple"), on(O("plate"), neg=True)),
  scene=S(o("plate_1", 0.5, 0.15), o("apple_1", 0.5, 0.15, z=0.06), o("apple_2", 0.4, -0.2)), out=["apple_2"])
I("take the mug that isn't white", pick(O("mug", ex=[X("white")])),
  scene=S(o("mug_1", 0.4, 0.1, "white"), o("mug_2", 0.5, -0.1, "white"), o("mug_3", 0.6, 0.2, "green")), out=["mug_3"])
I("grab a bowl other than the black one", pick(O("bowl", ex=[X("black")])),
  scene=S(o("bowl_1", 0.4, 0.2, "black"), o("bowl_2", 0.4, 0.0, "white"), o("bowl_3", 0.4, -0.2, "white")),
  out=["defer"], note="two non-black bowls")
I("the block that is not next to the plate, pick it", pick(O("block"), nxt(O("plate"), neg=True)))
I("put the cup that isn't red on the plate", put(O("cup", ex=[X("red")]), on(O("plate"))),
  scene=S(*cups_rb, o("plate_1", 0.65, 0.0)), out=["cup_2", "plate_1"])
I("pick any block but the green one", pick(O("block", ex=[X("green")])),
  scene=S(o("block_1", 0.4, 0.1, "green"), o("block_2", 0.5, -0.1, "yellow")), out=["block_2"])
I("take the spoon, not the fork", pick(O("spoon", ex=[O("fork")])),
  scene=S(o("spoon_1", 0.45, 0.1), o("fork_1", 0.45, -0.1)), out=["spoon_1"])


sec("dev", "exclusion", "spoken")
I("no no not the red one, the blue cup", pick(O("cup", "blue", ex=[X("red")])),
  scene=S(*cups_rb, o("cup_3", 0.6, 0.0, "green")), out=["cup_2"])
I("the other bowl, not the black one", pick(O("bowl", ex=[X("black")])),
  note="one phrase: the exclusion carries the contrast")
I("uh the mug that's not white. grab that", pick(O("mug", ex=[X("white")])))
I("anything except the apple, just grab it", pick(O("object", ex=[O("apple")])),
  note="'just' is a filler")

# --------------------------------------------------------------- other
sec("dev", "other", "crowd")
I("put the red cup on the plate and the other cup in the bowl",
  put(O("cup", "red"), on(O("plate"))), put(O("cup", other=True), in_(O("bowl"))),
  scene=S(o("cup_1", 0.4, 0.2, "red"), o("cup_2", 0.4, -0.2, "red"), o("plate_1", 0.6, 0.2), o("bowl_1", 0.6, -0.2)),
  out=["defer"], note="two red cups: the first pick is ambiguous")
I("put the red cup on the plate and the other cup in the bowl",
  put(O("cup", "red"), on(O("plate"))), put(O("cup", other=True), in_(O("bowl"))),
  scene=S(o("cup_1", 0.4, 0.2, "red"), o("cup_2", 0.4, -0.2, "blue"), o("plate_1", 0.6, 0.2), o("bowl_1", 0.6, -0.2)),
  out=["cup_1", "plate_1", "cup_2", "bowl_1"])
I("place one apple in the bowl, then put the other apple on the plate",
  put(O("apple"), in_(O("bowl"))), put(O("apple", other=True), on(O("plate"))),
  note="'one apple' = any apple: the program cannot say 'any', so grounding clarifies between them")
I("move the lemon to the plate, then the other lemon next to it",
  put(O("lemon"), on(O("plate"))), pick(O("lemon", other=True)), place(HELD, nxt(DEST)),
  note="'next to it' after a place: the previous destination")
I("grab the other mug", pick(O("mug", other=True)))
I("put the white mug in the basket and the other mug on the tray",
  put(O("mug", "white"), in_(O("basket"))), put(O("mug", other=True), on(O("tray"))),
  scene=S(o("mug_1", 0.4, 0.2, "white"), o("mug_2", 0.45, -0.1, "red"), o("basket_1", 0.65, 0.2),
          o("tray_1", 0.65, -0.25)), out=["mug_1", "basket_1", "mug_2", "tray_1"])

# --------------------------------------------------------------- coordination
sec("dev", "coordination", "benchmark-paraphrase")
I("put the alphabet soup and the cream cheese in the basket",
  put(O("alphabet soup"), in_(O("basket"))), put(O("cream cheese"), in_(O("basket"))),
  scene=S(o("alphabet-soup_1", 0.4, 0.2), o("cream-cheese_1", 0.45, 0.0), o("ketchup_1", 0.4, -0.1),
          o("basket_1", 0.65, -0.2)), out=["alphabet-soup_1", "basket_1", "cream-cheese_1", "basket_1"])
I("put both the alphabet soup and the cream cheese box in the basket",
  put(O("alphabet soup"), in_(O("basket"))), put(O("cream cheese box"), in_(O("basket"))),
  scene=S(o("alphabet-soup_1", 0.4, 0.2), o("cream-cheese-box_1", 0.45, 0.0), o("basket_1", 0.65, -0.2)),
  out=["alphabet-soup_1", "basket_1", "cream-cheese-box_1", "basket_1"])
I("put both the alphabet soup and the tomato sauce in the basket",
  put(O("alphabet soup"), in_(O("basket"))), put(O("tomato sauce"), in_(O("basket"))))
I("put the cream cheese box and the butter into the basket",
  put(O("cream cheese box"), in_(O("basket"))), put(O("butter"), in_(O("basket"))),
  scene=S(o("cream-cheese-box_1", 0.4, 0.2), o("butter_1", 0.45, 0.0), o("milk_1", 0.4, -0.1),
          o("basket_1", 0.65, -0.2)), out=["cream-cheese-box_1", "basket_1", "butter_1", "basket_1"])
I("place the white mug on the left plate and the yellow and white mug on the right plate",
  put(O("mug", "white"), on(O("plate")), daf=["leftmost"]),
  put(O("mug", "yellow and white"), on(O("plate")), daf=["rightmost"]))
I("put the ketchup in the basket and the milk on the plate",
  put(O("ketchup"), in_(O("basket"))), put(O("milk"), on(O("plate"))),
  scene=S(o("ketchup_1", 0.4, 0.2), o("milk_1", 0.4, -0.05), o("basket_1", 0.65, 0.15), o("plate_1", 0.65, -0.2)),
  out=["ketchup_1", "basket_1", "milk_1", "plate_1"])
I("pick up the bbq sauce and the salad dressing and put them in the basket",
  put(O("bbq sauce"), in_(O("basket"))), put(O("salad dressing"), in_(O("basket"))),
  note="'them' = both picked objects: expands like coordination")
I("put the banana and the apple in the bowl", put(O("banana"), in_(O("bowl"))), put(O("apple"), in_(O("bowl"))),
  scene=S(o("banana_1", 0.4, 0.2), o("apple_1", 0.4, -0.05), o("bowl_1", 0.6, -0.2)),
  out=["banana_1", "bowl_1", "apple_1", "bowl_1"])

sec("dev", "coordination", "crowd")
I("put the red block on the blue block and the green block on the red block",
  put(O("block", "red"), on(O("block", "blue"))), put(O("block", "green"), on(O("block", "red"))))
I("move the lemon into the bowl and the lime onto the plate",
  put(O("lemon"), in_(O("bowl"))), put(O("lime"), on(O("plate"))),
  scene=S(o("lemon_1", 0.4, 0.2), o("lime_1", 0.4, -0.05), o("bowl_1", 0.65, 0.15), o("plate_1", 0.65, -0.2)),
  out=["lemon_1", "bowl_1", "lime_1", "plate_1"])

# --------------------------------------------------------------- plurals
sec("dev", "plural", "benchmark-paraphrase")
pots2 = [o("moka-pot_1", 0.4, 0.2), o("moka-pot_2", 0.4, -0.05), o("stove_1", 0.65, -0.1)]
both = ["moka-pot_1", "moka-pot_2"]
I("place both moka pots on the stove", pick(O("moka pot", n=2)), place(HELD, on(O("stove"))),
  scene=S(*pots2), out=[both, "stove_1", both, "stove_1"])
I("place both moka pots on the stove", pick(O("moka pot", n=2)), place(HELD, on(O("stove"))),
  scene=S(*pots2, o("moka-pot_3", 0.3, 0.3)), out=["defer"], note="three moka pots for 'both'")
I("put all the red blocks in the bowl", pick(O("block", "red", n="all")), place(HELD, in_(O("bowl"))),
  scene=S(o("block_1", 0.4, 0.2, "red"), o("block_2", 0.45, 0.0, "red"), o("block_3", 0.4, -0.15, "blue"),
          o("bowl_1", 0.65, -0.1)),
  out=[["block_1", "block_2"], "bowl_1", ["block_1", "block_2"], "bowl_1"])
I("put the two black bowls on the tray", pick(O("bowl", "black", n=2)), place(HELD, on(O("tray"))))
I("move both apples to the plate", pick(O("apple", n=2)), place(HELD, on(O("plate"))))
I("put the apples in the basket", pick(O("apple", n="all")), place(HELD, in_(O("basket"))),
  note="a bare plural = all of them")
I("stack both red blocks on the green block", pick(O("block", "red", n=2)), place(HELD, on(O("block", "green"))),
  scene=S(o("block_1", 0.4, 0.2, "red"), o("block_2", 0.45, 0.0, "red"), o("block_3", 0.55, -0.2, "green"),
          cam=False), out=[["block_1", "block_2"], "block_3", ["block_1", "block_2"], "block_3"])
I("put all three cups in the sink", pick(O("cup", n=3)), place(HELD, in_(O("sink"))),
  note="'all three' = count 3")

# --------------------------------------------------------------- ellipsis
sec("dev", "ellipsis", "benchmark-paraphrase")
I("put the white mug on the plate and the chocolate pudding to the right of the plate",
  put(O("mug", "white"), on(O("plate"))), pick(O("chocolate pudding")), place(HELD, right(O("plate"))),
  note="the plate is said again: an ordinary anchor")
I("put the mug on the plate and the pudding to its right",
  put(O("mug"), on(O("plate"))), pick(O("pudding")), place(HELD, right(DEST)),
  scene=S(o("mug_1", 0.4, 0.2), o("pudding_1", 0.4, -0.1), o("plate_1", 0.6, 0.0), cam=False),
  out=["mug_1", "plate_1", "pudding_1", "plate_1"])
I("put the mug on the plate and the pudding to its right",
  put(O("mug"), on(O("plate"))), pick(O("pudding")), place(HELD, right(DEST)),
  scene=S(o("mug_1", 0.4, 0.2), o("pudding_1", 0.4, -0.1), o("plate_1", 0.6, 0.0)),
  out=["mug_1", "plate_1", "pudding_1", "defer"], note="robot and camera right disagree for the last place")
I("place the banana in the bowl and the apple too",
  put(O("banana"), in_(O("bowl"))), pick(O("apple")), place(HELD, in_(DEST)),
  note="'too' = the same destination")
I("put the cup on the plate and the spoon to the left",
  put(O("cup"), on(O("plate"))), pick(O("spoon")), place(HELD, left(DEST)))
I("set the red block on the tray and the blue one beside it",
  put(O("block", "red"), on(O("tray"))), pick(O("block", "blue")), place(HELD, nxt(DEST)),
  note="'the blue one' = the blue block (ellipsis of the noun)")

# --------------------------------------------------------------- regions
sec("dev", "region", "benchmark-paraphrase")
I("pick up the black bowl from the table center and place it on the plate",
  pick(O("bowl", "black"), on(T("center"))), place(HELD, on(O("plate"))),
  scene=S(o("bowl_1", 0.5, 0.0, "black"), o("bowl_2", 0.35, 0.3, "black"), o("plate_1", 0.65, -0.3),
          o("table_1", 0.5, 0.0, z=-0.01, graspable=False)), out=["bowl_1", "plate_1"])
I("put the cup in the middle of the table", put(O("cup"), on(T("center"))))
I("put the apple on the left side of the table", put(O("apple"), on(T("left"))))
I("move the mug to the back left corner of the table", put(O("mug"), on(T("back_left"))))
I("put the bowl in the back corner", put(O("bowl"), on(T("back")), dun=["corner"]),
  note="'corner' without a side is ambiguous between back_left and back_right")
I("grab the cup on the right side of the table", pick(O("cup"), on(T("right"))),
  scene=S(o("cup_1", 0.5, 0.3), o("cup_2", 0.5, -0.3), cam=False), out=["cup_2"])
I("slide the plate to the front of the table", put(O("plate"), on(T("front"))))
I("put the lemon on my left side of the table", put(O("lemon"), on(T("left")), cue="user"))
I("take the block from the center of the table", pick(O("block"), on(T("center"))),
  scene=S(o("block_1", 0.5, 0.0), o("block_2", 0.3, 0.35), o("block_3", 0.7, -0.35)), out=["block_1"])

# --------------------------------------------------------------- parts
sec("dev", "part", "benchmark-paraphrase")
cab = [o("cabinet_1", 0.6, -0.25, material="wood", graspable=False),
       o("drawer_1", 0.6, -0.25, cat="drawer", part="top drawer", part_of="cabinet_1", z=0.33, graspable=False,
         receptacle=True),
       o("drawer_2", 0.6, -0.25, cat="drawer", part="middle drawer", part_of="cabinet_1", z=0.2, graspable=False,
         receptacle=True),
       o("drawer_3", 0.6, -0.25, cat="drawer", part="bottom drawer", part_of="cabinet_1", z=0.07, graspable=False,
         receptacle=True)]
I("put the black bowl in the top drawer of the wooden cabinet",
  put(O("bowl", "black"), in_(O("drawer", part="top drawer", of=O("cabinet", m="wood")))),
  scene=S(o("bowl_1", 0.4, 0.15, "black"), *cab), out=["bowl_1", "drawer_1"])
I("pick up the book and place it in the back compartment of the caddy",
  pick(O("book")), place(HELD, in_(O("compartment", part="back compartment", of=O("caddy")))),
  scene=S(o("book_1", 0.4, 0.2), o("caddy_1", 0.6, -0.2, size=(0.46, 0.3, 0.1), graspable=False),
          o("compartment_1", 0.71, -0.2, size=(0.22, 0.3, 0.1), part="back compartment", part_of="caddy_1",
            graspable=False, receptacle=True),
          o("compartment_2", 0.49, -0.2, size=(0.22, 0.3, 0.1), part="front compartment", part_of="caddy_1",
            graspable=False, receptacle=True)),
  out=["book_1", "compartment_1"])
I("put the moka pot on the stove's front burner",
  put(O("moka pot"), on(O("burner", part="front burner", of=O("stove")))))
I("put the bowl in the cabinet's middle drawer",
  put(O("bowl"), in_(O("drawer", part="middle drawer", of=O("cabinet")))),
  scene=S(o("bowl_1", 0.4, 0.15), *cab), out=["bowl_1", "drawer_2"])
I("pick up the black bowl in the top drawer of the wooden cabinet and place it on the plate",
  pick(O("bowl", "black"), in_(O("drawer", part="top drawer", of=O("cabinet", m="wood")))),
  place(HELD, on(O("plate"))),
  scene=S(o("bowl_1", 0.6, -0.25, "black", z=0.33), o("bowl_2", 0.4, 0.2, "black"), *cab, o("plate_1", 0.4, -0.05)),
  out=["bowl_1", "plate_1"])
I("place the mug in the bottom drawer", put(O("mug"), in_(O("drawer", part="bottom drawer"))),
  scene=S(o("mug_1", 0.4, 0.15), *cab[:3]), out=["mug_1", "defer"],
  note="the scene's cabinet has no bottom drawer: missing-anchor")
I("put it in the left compartment", place(HELD, in_(O("compartment", part="left compartment"))))
I("put the ramekin on the back burner of the stove",
  put(O("ramekin"), on(O("burner", part="back burner", of=O("stove")))))
