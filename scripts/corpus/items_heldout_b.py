"""Held-out split, part B: household / benchmark task language (LIBERO, CALVIN, RLBench, VIMA
style tasks), said in new words.

HELD OUT (session 3): nobody but its author reads this file or heldout.jsonl; no parser or
grounding change is tuned on it. Written by hand, labels from the schema's meaning."""
# flake8: noqa
from build import I, sec
from kit import *

# --------------------------------------------------------------- plain tasks
sec("heldout", "plain", "benchmark-paraphrase")
I("the ketchup goes into the basket", put(O("ketchup"), in_(O("basket"))),
  scene=S(o("ketchup_1", 0.4, 0.2), o("bbq-sauce_1", 0.4, 0.0), o("basket_1", 0.65, -0.2)),
  out=["ketchup_1", "basket_1"])
I("get the tomato sauce into the tray", put(O("tomato sauce"), in_(O("tray"))),
  scene=S(o("tomato-sauce_1", 0.4, 0.2), o("ketchup_1", 0.4, 0.0), o("tray_1", 0.65, -0.2)),
  out=["tomato-sauce_1", "tray_1"])
I("stick the milk carton in the basket", put(O("milk carton"), in_(O("basket"))),
  scene=S(o("milk-carton_1", 0.4, 0.2, size=(0.07, 0.07, 0.2)), o("orange-juice_1", 0.4, 0.0), o("basket_1", 0.65, -0.2)),
  out=["milk-carton_1", "basket_1"], note="'stick ... in' = put")
I("the wine bottle belongs on the rack", put(O("wine bottle"), on(O("rack"))),
  scene=S(o("wine-bottle_1", 0.4, 0.2), o("rack_1", 0.65, -0.2)), out=["wine-bottle_1", "rack_1"],
  note="'X belongs on Y' = put X on Y")
I("move the black bowl from the cookie box over to the plate",
  pick(O("bowl", "black"), on(O("cookie box"))), place(HELD, on(O("plate"))),
  scene=S(o("cookie-box_1", 0.45, 0.25), o("bowl_1", 0.45, 0.25, "black", z=0.08), o("bowl_2", 0.4, -0.15, "black"),
          o("plate_1", 0.68, -0.1)), out=["bowl_1", "plate_1"], note="'from the cookie box' = the bowl on it")
I("the bowl by the ramekin needs to go on the plate", pick(O("bowl"), near(O("ramekin"))), place(HELD, on(O("plate"))),
  scene=S(o("ramekin_1", 0.45, 0.35), o("bowl_1", 0.45, 0.2), o("bowl_2", 0.45, -0.2), o("plate_1", 0.72, 0.0)),
  out=["bowl_1", "plate_1"])
I("put the rubbish in the bin", put(O("rubbish"), in_(O("bin"))),
  scene=S(o("rubbish_1", 0.4, 0.15, size=(0.06, 0.06, 0.04)), o("bin_1", 0.6, -0.2, size=(0.25, 0.25, 0.2), receptacle=True)),
  out=["rubbish_1", "bin_1"])
I("lay the knife onto the chopping board", put(O("knife"), on(O("chopping board"))),
  scene=S(o("knife_1", 0.4, 0.2), o("chopping-board_1", 0.6, -0.15, size=(0.3, 0.2, 0.02), receptacle=True)),
  out=["knife_1", "chopping-board_1"])
I("take the lid off the saucepan", pick(O("lid"), on(O("saucepan"))),
  scene=S(o("saucepan_1", 0.5, 0.2, size=(0.2, 0.2, 0.1)), o("lid_1", 0.5, 0.2, z=0.11, size=(0.2, 0.2, 0.02)),
          o("lid_2", 0.4, -0.2, size=(0.12, 0.12, 0.02))), out=["lid_1"])
I("put the money in the safe", put(O("money"), in_(O("safe"))))
I("slide the tray into the oven", put(O("tray"), in_(O("oven"))))
I("get the umbrella out of the umbrella stand", pick(O("umbrella"), in_(O("umbrella stand"))))
I("fit the star into the shape sorter", put(O("star"), in_(O("shape sorter"))), note="'fit ... into' = put")
I("take the left book and put it on top of the shelf", pick(O("book"), af=["leftmost"]), place(HELD, on(O("shelf"))),
  scene=S(*row("book", 2, x=0.4, y0=0.2, dy=-0.35), o("shelf_1", 0.7, 0.0, size=(0.2, 0.5, 0.3), receptacle=True),
          cam=False), out=["book_1", "shelf_1"])

sec("heldout", "plain", "crowd")
I("could the pear go in the fruit bowl", put(O("pear"), in_(O("fruit bowl"))),
  scene=S(o("pear_1", 0.4, 0.15), o("fruit-bowl_1", 0.62, -0.15, size=(0.22, 0.22, 0.08))),
  out=["pear_1", "fruit-bowl_1"], note="a request phrased as a question")
I("tomato onto the cutting board", put(O("tomato"), on(O("cutting board"))),
  scene=S(o("tomato_1", 0.4, 0.2, "red"), o("cutting-board_1", 0.6, -0.15, size=(0.3, 0.2, 0.02), receptacle=True)),
  out=["tomato_1", "cutting-board_1"])

# --------------------------------------------------------------- multi-word names
sec("heldout", "multiword", "benchmark-paraphrase")
I("grab the hot sauce, not the soy sauce", pick(O("hot sauce", ex=[O("soy sauce")])),
  scene=S(o("hot-sauce_1", 0.45, 0.12), o("soy-sauce_1", 0.45, -0.12)), out=["hot-sauce_1"])
I("pick up the chocolate bar", pick(O("chocolate bar")),
  scene=S(o("chocolate-pudding_1", 0.45, 0.12), o("chocolate-bar_1", 0.45, -0.12, size=(0.15, 0.06, 0.02))),
  out=["chocolate-bar_1"])
I("the paper towel roll, put it next to the sink", pick(O("paper towel roll")), place(HELD, nxt(O("sink"))))
I("the coffee can goes up on the shelf", put(O("coffee can"), on(O("shelf"))),
  scene=S(o("coffee-can_1", 0.4, 0.2), o("soup-can_1", 0.4, 0.0), o("shelf_1", 0.7, -0.2, size=(0.2, 0.4, 0.3),
                                                                          receptacle=True)),
  out=["coffee-can_1", "shelf_1"])
I("pass me the cutting board", pick(O("cutting board")), note="'pass me' = hand me: a pick")
I("just the tomato please", pick(O("tomato")),
  scene=S(o("tomato-sauce_1", 0.45, 0.12), o("tomato_1", 0.45, -0.12, "red")), out=["tomato_1"],
  note="a tomato sauce is not a tomato")
I("put the cream cheese box on top of the butter", put(O("cream cheese box"), on(O("butter"))),
  scene=S(o("cream-cheese-box_1", 0.4, 0.2), o("butter_1", 0.55, -0.15), o("milk_1", 0.35, -0.3)),
  out=["cream-cheese-box_1", "butter_1"])
I("the sauce, pass it over", pick(O("sauce")),
  scene=S(o("hot-sauce_1", 0.45, 0.2), o("soy-sauce_1", 0.45, 0.0), o("bread_1", 0.45, -0.2)), out=["defer"],
  note="two different sauces for the head noun")

# --------------------------------------------------------------- parts
sec("heldout", "part", "benchmark-paraphrase")
wcab = [o("cabinet_1", 0.62, -0.25, "white", graspable=False),
        o("drawer_1", 0.62, -0.25, cat="drawer", part="top drawer", part_of="cabinet_1", z=0.33, graspable=False,
          receptacle=True),
        o("drawer_2", 0.62, -0.25, cat="drawer", part="bottom drawer", part_of="cabinet_1", z=0.07, graspable=False,
          receptacle=True)]
I("the spoon goes in the white cabinet's top drawer",
  put(O("spoon"), in_(O("drawer", part="top drawer", of=O("cabinet", "white")))),
  scene=S(o("spoon_1", 0.4, 0.2), *wcab), out=["spoon_1", "drawer_1"])
I("the bottom drawer of the white cabinet is where the black bowl goes",
  put(O("bowl", "black"), in_(O("drawer", part="bottom drawer", of=O("cabinet", "white")))),
  scene=S(o("bowl_1", 0.4, 0.2, "black"), o("bowl_2", 0.35, -0.05, "white"), *wcab), out=["bowl_1", "drawer_2"])
stove2 = [o("stove_1", 0.62, 0.0, graspable=False),
          o("burner_1", 0.52, 0.1, part="front left burner", part_of="stove_1", z=0.055, graspable=False,
            receptacle=True),
          o("burner_2", 0.52, -0.1, part="front right burner", part_of="stove_1", z=0.055, graspable=False,
            receptacle=True),
          o("burner_3", 0.72, 0.1, part="back left burner", part_of="stove_1", z=0.055, graspable=False,
            receptacle=True)]
I("take the pot off the back left burner", pick(O("pot"), on(O("burner", part="back left burner"))),
  scene=S(o("pot_1", 0.72, 0.1, z=0.12), o("pot_2", 0.35, -0.3), *stove2), out=["pot_1"])
I("set the kettle on the stove's front right burner",
  put(O("kettle"), on(O("burner", part="front right burner", of=O("stove")))),
  scene=S(o("kettle_1", 0.35, 0.3), *stove2), out=["kettle_1", "burner_2"])
I("put the saucepan on the back right burner", put(O("saucepan"), on(O("burner", part="back right burner"))),
  scene=S(o("saucepan_1", 0.35, 0.3, size=(0.2, 0.2, 0.1)), *stove2), out=["saucepan_1", "defer"],
  note="this stove has no back right burner")
caddy = [o("caddy_1", 0.6, -0.2, size=(0.46, 0.3, 0.1), graspable=False),
         o("compartment_1", 0.71, -0.2, size=(0.22, 0.3, 0.1), part="rear compartment", part_of="caddy_1",
           graspable=False, receptacle=True),
         o("compartment_2", 0.49, -0.2, size=(0.22, 0.3, 0.1), part="front compartment", part_of="caddy_1",
           graspable=False, receptacle=True)]
I("tuck the notebook into the rear compartment of the caddy",
  put(O("notebook"), in_(O("compartment", part="rear compartment", of=O("caddy")))),
  scene=S(o("notebook_1", 0.4, 0.2, size=(0.2, 0.14, 0.02)), *caddy), out=["notebook_1", "compartment_1"])
I("put the pen in the middle compartment of the caddy",
  put(O("pen"), in_(O("compartment", part="middle compartment", of=O("caddy")))),
  scene=S(o("pen_1", 0.4, 0.2, size=(0.14, 0.02, 0.02)), *caddy), out=["pen_1", "defer"],
  note="the caddy has a rear and a front compartment only")

# --------------------------------------------------------------- regions
sec("heldout", "region", "benchmark-paraphrase")
I("leave the cup in the front left corner", put(O("cup"), on(T("front_left"))), note="'leave X in Y' = put")
I("the apple that's at the back right of the table, grab it", pick(O("apple"), on(T("back_right"))),
  scene=S(o("apple_1", 0.72, 0.3), o("apple_2", 0.72, -0.3), o("apple_3", 0.3, 0.3), cam=False), out=["apple_2"])
I("take the mug off the middle of the table", pick(O("mug"), on(T("center"))),
  scene=S(o("mug_1", 0.5, 0.02), o("mug_2", 0.3, 0.33), o("mug_3", 0.7, -0.33)), out=["mug_1"])
I("shift the bowl over to the left side of the table", put(O("bowl"), on(T("left"))), note="'shift' = move")
I("the plate on the right hand side of the table", pick(O("plate"), on(T("right"))),
  scene=S(o("plate_1", 0.5, 0.3), o("plate_2", 0.5, -0.3)), out=["defer"],
  note="'right hand side' = right side; robot and camera halves disagree")

# --------------------------------------------------------------- coordination, plurals
sec("heldout", "coordination", "benchmark-paraphrase")
I("the alphabet soup and the ketchup both go in the basket",
  put(O("alphabet soup"), in_(O("basket"))), put(O("ketchup"), in_(O("basket"))),
  scene=S(o("alphabet-soup_1", 0.4, 0.2), o("ketchup_1", 0.4, 0.0), o("milk_1", 0.35, -0.2), o("basket_1", 0.65, -0.2)),
  out=["alphabet-soup_1", "basket_1", "ketchup_1", "basket_1"])
I("put the cross in the box, then the ring into the same box",
  put(O("cross"), in_(O("box"))), pick(O("ring")), place(HELD, in_(DEST)),
  scene=S(o("cross_1", 0.35, 0.2), o("ring_1", 0.35, -0.1), o("box_1", 0.65, 0.0, size=(0.2, 0.2, 0.1))),
  out=["cross_1", "box_1", "ring_1", "box_1"], cls="ellipsis", note="'the same box' = the previous destination")
I("butter onto the plate, milk into the basket", put(O("butter"), on(O("plate"))), put(O("milk"), in_(O("basket"))),
  scene=S(o("butter_1", 0.35, 0.2), o("milk_1", 0.35, -0.05), o("plate_1", 0.65, 0.2), o("basket_1", 0.65, -0.2)),
  out=["butter_1", "plate_1", "milk_1", "basket_1"])
I("white mug to the left plate, red mug to the right one",
  put(O("mug", "white"), on(O("plate")), daf=["leftmost"]), put(O("mug", "red"), on(O("plate")), daf=["rightmost"]),
  scene=S(o("mug_1", 0.35, 0.12, "white"), o("mug_2", 0.35, -0.12, "red"), o("plate_1", 0.65, 0.25),
          o("plate_2", 0.65, -0.25), cam=False), out=["mug_1", "plate_1", "mug_2", "plate_2"])

sec("heldout", "plural", "benchmark-paraphrase")
I("put the moka pots, both of them, on the stove", pick(O("moka pot", n=2)), place(HELD, on(O("stove"))),
  scene=S(o("moka-pot_1", 0.4, 0.2), o("moka-pot_2", 0.4, -0.05), o("stove_1", 0.68, -0.1, graspable=False)),
  out=[["moka-pot_1", "moka-pot_2"], "stove_1"] * 2)
I("every red block goes in the drawer", pick(O("block", "red", n="all")), place(HELD, in_(O("drawer"))),
  scene=S(o("block_1", 0.4, 0.2, "red"), o("block_2", 0.4, 0.05, "blue"), o("block_3", 0.35, -0.1, "red"),
          o("drawer_1", 0.65, -0.2, size=(0.28, 0.28, 0.1), graspable=False, receptacle=True)),
  out=[["block_1", "block_3"], "drawer_1"] * 2)
I("put the three wine bottles on the rack", pick(O("wine bottle", n=3)), place(HELD, on(O("rack"))),
  scene=S(o("wine-bottle_1", 0.35, 0.25), o("wine-bottle_2", 0.35, 0.1), o("wine-bottle_3", 0.35, -0.05),
          o("rack_1", 0.65, -0.2)), out=[["wine-bottle_1", "wine-bottle_2", "wine-bottle_3"], "rack_1"] * 3)
I("both yellow blocks into the blue bowl", pick(O("block", "yellow", n=2)), place(HELD, in_(O("bowl", "blue"))),
  scene=S(o("block_1", 0.4, 0.2, "yellow"), o("block_2", 0.4, 0.05, "yellow"), o("block_3", 0.4, -0.1, "yellow"),
          o("bowl_1", 0.65, -0.2, "blue")), out=["defer"], note="three yellow blocks for 'both'")

# --------------------------------------------------------------- actions the program cannot do
sec("heldout", "verb-unsupported", "benchmark-paraphrase")
I("switch on the light bulb", err=True)
I("nudge the pink block a little to the left", err=True,
  scene=S(o("block_1", 0.5, 0.0, "pink")), out=["defer"], note="pushing is not pick and place")
I("rotate the blue block to the right", err=True)
I("push the sliding door to the right", err=True)
I("pull the drawer open", err=True)
I("water the plant", err=True)
I("switch the burner on, then put the pot on it", err=True,
  note="the place depends on the unsupported action ('it' = the burner)")
I("sweep the dice into the square without touching the line", err=True)
I("put the bowl in the drawer and shut the drawer", put(O("bowl"), in_(O("drawer"))), top=["shut the drawer"])
I("stack up the blocks", err=True, note="which block goes on which is not said: no destination")

sec("heldout", "unparsed", "benchmark-paraphrase")
I("put the red swirl block into the purple bowl", put(O("block", "red"), in_(O("bowl", "purple")), un=["swirl"]),
  scene=S(o("block_1", 0.4, 0.15, "red"), o("block_2", 0.4, -0.1, "red"), o("bowl_1", 0.65, 0.0, "purple")),
  out=["defer"], note="a texture the program cannot carry")
I("put the polka dot heart in the green frame", put(O("heart"), in_(O("frame", "green")), un=["polka dot"]),
  scene=S(o("heart_1", 0.4, 0.15), o("frame_1", 0.65, -0.1, "green", size=(0.15, 0.15, 0.03), receptacle=True)),
  out=["defer"], note="even with a single heart, a reported word never executes")
I("place the wooden heart in the green frame", put(O("heart", m="wood"), in_(O("frame", "green"))),
  scene=S(o("heart_1", 0.4, 0.15, material="plastic"), o("heart_2", 0.4, -0.1, material="wood"),
          o("frame_1", 0.65, 0.0, "green", size=(0.15, 0.15, 0.03), receptacle=True)),
  out=["heart_2", "frame_1"], cls="attribute")
I("rotate the letter R by ninety degrees", err=True, cls="verb-unsupported")
I("put the cup in the sink with the opening facing down", put(O("cup"), in_(O("sink")), dun=["opening facing down"]))
