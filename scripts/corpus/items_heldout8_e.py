"""heldout8, part E (author F13, ids 101-199 of each class): ``benchmark-paraphrase-7``.

Task language in the style of manipulation benchmarks (LIBERO, CALVIN, RLBench, VIMA,
Language-Table, BEHAVIOR, RoboCasa, Open-X / Bridge) and the way people paraphrase it,
reworded by hand (no benchmark sentence copied): pick / place with multi-word object names,
table regions, parts, plural and coordinated puts, unsupported verbs. Conventions: the
docstring of ``items_heldout8_d.py``.
"""

from build import I, sec
from kit import *

from items_heldout8_d import inside, table

H = "heldout8"
SRC = "benchmark-paraphrase-7"


def cabinet(x: float = 0.7, y: float = 0.3, material: str | None = "wood") -> list[dict]:
    """A cabinet with a top and a bottom drawer (parts, receptacles)."""
    kw = {"material": material} if material else {}
    return [o("cabinet_1", x, y, z=0.2, graspable=False, **kw),
            o("drawer_top", x, y, cat="drawer", z=0.33, part_of="cabinet_1", part="top drawer", graspable=False),
            o("drawer_bottom", x, y, cat="drawer", z=0.08, part_of="cabinet_1", part="bottom drawer", graspable=False)]


# ============================================================================ benchmark-paraphrase-7
sec(H, "multiword", SRC, first=101)
I("pick up the alphabet soup and drop it into the wicker basket",
  put(O("alphabet soup"), in_(O("basket", m="wicker"))),
  scene=S(o("alphabet-soup_1", 0.4, 0.2, cat="alphabet soup"), o("tomato-sauce_1", 0.4, 0.0, cat="tomato sauce"),
          o("basket_1", 0.65, -0.2, material="wicker"), o("basket_2", 0.65, 0.25, material="plastic")),
  out=["alphabet-soup_1", "basket_1"],
  note="one alphabet soup; 'wicker' is a material, the plastic basket does not fit it; the soup fits the basket")
I("grab the sauce and put it into the basket",
  put(O("sauce"), in_(O("basket"))),
  scene=S(o("bbq-sauce_1", 0.4, 0.2, cat="bbq sauce"), o("tomato-sauce_1", 0.4, -0.05, cat="tomato sauce"),
          o("basket_1", 0.65, -0.25)),
  out=["defer"],
  note="'sauce' is the head of both labels (bbq sauce, tomato sauce): two equal candidates, the pick must ask")
I("set the wine bottle on top of the wooden cabinet",
  put(O("wine bottle"), on(O("cabinet", m="wood"))),
  scene=S(o("wine-bottle_1", 0.35, 0.0, cat="wine bottle"), o("bottle_1", 0.35, -0.2),
          o("cabinet_1", 0.7, 0.3, material="wood", graspable=False),
          o("cabinet_2", 0.7, -0.3, material="metal", graspable=False)),
  out=["wine-bottle_1", "cabinet_1"],
  note="'on top of' = on; the wine bottle is its own kind (the plain bottle is not one); the wooden cabinet is cabinet_1")

sec(H, "part", SRC, first=101)
I("place the black bowl into the cabinet's top drawer, then shut the drawer",
  put(O("bowl", "black"), in_(O("drawer", part="top drawer", of=O("cabinet")))),
  top=("shut the drawer",),
  scene=S(o("bowl_1", 0.35, 0.0, "black"), o("bowl_2", 0.35, -0.25, "white"), *cabinet()),
  out=["bowl_1", "drawer_top"],
  note="a part with its parent; the trailing unsupported step ('shut') is a top-level span and the put does not "
       "depend on it (README), so it executes: the black bowl into drawer_top")
I("move the small pot onto the front burner of the stove",
  put(O("pot", s="small"), on(O("burner", part="front burner", of=O("stove")))),
  scene=S(o("pot_1", 0.35, 0.3, size=(0.16, 0.16, 0.1), size_attr="small"),
          o("pot_2", 0.35, -0.3, size=(0.24, 0.24, 0.14), size_attr="large"),
          o("stove_1", 0.65, 0.0, graspable=False),
          o("burner_front", 0.58, 0.0, cat="burner", z=0.055, part_of="stove_1", part="front burner", graspable=False),
          o("burner_back", 0.72, 0.0, cat="burner", z=0.055, part_of="stove_1", part="back burner", graspable=False,
            size=(0.12, 0.15, 0.01))),
  out=["pot_1", "burner_front"],
  note="the small pot (size word stated by the detector) onto the stove's front burner; the burner's top covers "
       "well over 30 % of the pot's footprint")
I("put the eraser in the back compartment of the caddy",
  put(O("eraser"), in_(O("compartment", part="back compartment", of=O("caddy")))),
  scene=S(o("eraser_1", 0.35, 0.1, "pink", size=(0.05, 0.02, 0.01)),
          o("caddy_1", 0.65, -0.15, graspable=False),
          o("compartment_front", 0.65, -0.2, cat="compartment", z=0.05, part_of="caddy_1", part="front compartment",
            graspable=False, receptacle=True)),
  out=["eraser_1", "defer"],
  note="the caddy declares only a front compartment: the part named is missing, so the place aborts "
       "(missing-anchor) after the pick of the one eraser")

sec(H, "verb-unsupported", SRC, first=101)
I("pull open the cabinet's top drawer", err=True,
  note="opening is an action the robot does not have, and nothing else is asked: an error")
I("switch the stove on and then set the moka pot on top of it", err=True,
  note="the put depends on the unsupported step (the pot goes on the stove that was to be switched on): an error")
I("rotate the pink block a quarter turn to the left", err=True,
  note="rotating is unsupported and is the whole request: an error")
I("push the blue block toward the front edge", err=True,
  note="pushing is unsupported (README): an error")

sec(H, "region", SRC, first=101)
I("take the black bowl at the center of the table and set it on the plate",
  put(O("bowl", "black"), on(O("plate")), on(T("center"))),
  scene=S(table(), o("bowl_1", 0.5, 0.0, "black"), o("bowl_2", 0.5, 0.42, "black"), o("plate_1", 0.3, -0.35)),
  out=["bowl_1", "plate_1"],
  note="the region is the source: bowl_1 stands in the centre third, bowl_2 near the left edge; one plate")
I("move the red block to the back left corner of the table",
  put(O("block", "red"), on(T("back_left"))),
  scene=S(table(), o("block_1", 0.4, 0.0, "red"), o("block_2", 0.4, -0.2, "blue"), cam=False),
  out=["block_1", "table_1"],
  note="a corner region as the destination (README: on whatever the preposition); robot frame only (no camera)")
I("place the tomato in the front right corner of the table",
  put(O("tomato"), on(T("front_right"))),
  scene=S(table(), o("tomato_1", 0.5, 0.1, "red"), o("apple_1", 0.6, -0.1, "red"), cam=False),
  out=["tomato_1", "table_1"],
  note="one tomato (the apple is another kind); the corner is the destination, robot frame only")

sec(H, "relation", SRC, first=101)
I("slide the blue cube next to the green star",
  put(O("cube", "blue"), nxt(O("star", "green"))),
  scene=S(o("cube_1", 0.4, 0.2, "blue"), o("cube_2", 0.4, 0.0, "red"), o("star_1", 0.6, -0.2, "green", size=(0.06, 0.06, 0.02)),
          o("star_2", 0.6, 0.25, "yellow", size=(0.06, 0.06, 0.02))),
  out=["cube_1", "star_1"],
  note="benchmark 'slide X next to Y' = put next_to (placeable, frame-free); one blue cube, one green star")
I("take the avocado out of the bowl and put it in the sink",
  put(O("avocado"), in_(O("sink")), in_(O("bowl"))),
  scene=S(o("bowl_1", 0.35, 0.2), inside("avocado_1", o("bowl_1", 0.35, 0.2)), o("avocado_2", 0.35, -0.05),
          o("sink_1", 0.7, -0.2, size=(0.4, 0.3, 0.15), z=0.075)),
  out=["avocado_1", "sink_1"],
  note="'out of Y' with Y a container = the source in Y (README); avocado_1 is in the bowl, avocado_2 beside it")

sec(H, "verb", SRC, first=101)
I("lift the red block up off the table",
  pick(O("block", "red"), on(O("table"))),
  scene=S(table(), o("block_1", 0.45, 0.15, "red"), o("block_2", 0.45, -0.15, "blue")),
  out=["block_1"],
  note="'lift X off Y' with Y a support = pick X on Y (README: off / from a support); one red block")
I("move over to the orange block and pick it up",
  pick(O("block", "orange")),
  scene=S(o("block_1", 0.45, 0.15, "orange"), o("block_2", 0.45, -0.15, "blue")), out=["block_1"],
  note="'go to X and pick it up' = pick X (README); 'move over to' is the same going")
I("relocate the red notebook onto the shelf",
  put(O("notebook", "red"), on(O("shelf"))),
  scene=S(o("notebook_1", 0.35, 0.2, "red", size=(0.2, 0.14, 0.02)), o("notebook_2", 0.35, -0.1, "blue", size=(0.2, 0.14, 0.02)),
          o("shelf_1", 0.7, 0.0, size=(0.25, 0.5, 0.02), z=0.2, receptacle=True, graspable=False)),
  out=["notebook_1", "shelf_1"],
  note="'relocate X onto Y' = put on (README); the category as said ('notebook'); the shelf top holds the book")
I("fetch the tennis ball",
  pick(O("tennis ball")),
  scene=S(o("tennis-ball_1", 0.45, 0.15, "yellow", cat="tennis ball"), o("golf-ball_1", 0.45, -0.15, "white",
                                                                        cat="golf ball", size=(0.045, 0.045, 0.045))),
  out=["tennis-ball_1"],
  note="'fetch' = pick; the golf ball is another kind of ball")

sec(H, "plural", SRC, first=101)
I("place every red cube in the blue bowl",
  put(O("cube", "red", n="all"), in_(O("bowl", "blue"))),
  scene=S(o("cube_1", 0.35, 0.2, "red"), o("cube_2", 0.35, 0.0, "red"), o("cube_3", 0.35, -0.2, "green"),
          o("bowl_1", 0.65, 0.15, "blue"), o("bowl_2", 0.65, -0.2, "white")),
  out=[["cube_1", "cube_2"], "bowl_1", ["cube_1", "cube_2"], "bowl_1"],
  note="'every X' = count all: both red cubes, one pair each, into the one blue bowl")
I("place the two moka pots onto the stove",
  put(O("moka pot", n=2), on(O("stove"))),
  scene=S(o("moka-pot_1", 0.35, 0.2, cat="moka pot"), o("moka-pot_2", 0.35, -0.05, cat="moka pot"),
          o("stove_1", 0.7, 0.0, graspable=False)),
  out=[["moka-pot_1", "moka-pot_2"], "stove_1", ["moka-pot_1", "moka-pot_2"], "stove_1"],
  note="'the two X' = count 2 and the scene holds exactly two moka pots")

sec(H, "coordination", SRC, first=101)
I("put both the tomato sauce and the butter into the basket",
  put(O("tomato sauce"), in_(O("basket"))), put(O("butter"), in_(O("basket"))),
  scene=S(o("tomato-sauce_1", 0.35, 0.25, cat="tomato sauce"), o("ketchup_1", 0.35, 0.05),
          o("butter_1", 0.35, -0.15), o("basket_1", 0.7, -0.1)),
  out=["tomato-sauce_1", "basket_1", "butter_1", "basket_1"],
  note="'both the X and the Y' is coordination (no count): two pairs sharing the stated basket; ketchup is "
       "not tomato sauce")
I("the white mug goes on the left plate and the red mug on the right plate",
  put(O("mug", "white"), on(O("plate")), daf=["leftmost"]), put(O("mug", "red"), on(O("plate")), daf=["rightmost"]),
  scene=S(o("mug_1", 0.35, 0.05, "white"), o("mug_2", 0.35, -0.1, "red"), o("plate_1", 0.65, 0.3),
          o("plate_2", 0.65, -0.3), cam=False),
  out=["mug_1", "plate_1", "mug_2", "plate_2"],
  note="'X goes on Y' = put; the second conjunct shares the verb; 'left plate' qualifies the destination; "
       "robot frame only (no camera): plate_1 is at +y")

sec(H, "ellipsis", SRC, first=101)
I("set the chocolate pudding on the tray, then the milk right next to it",
  put(O("chocolate pudding"), on(O("tray"))), put(O("milk"), nxt(DEST)),
  scene=S(o("chocolate-pudding_1", 0.35, 0.2, cat="chocolate pudding"), o("milk_1", 0.35, 0.0),
          o("orange-juice_1", 0.35, -0.2, cat="orange juice"), o("tray_1", 0.7, 0.0)),
  out=["chocolate-pudding_1", "tray_1", "milk_1", "tray_1"],
  note="'next to it' right after a place = next_to the previous destination (README); 'right' is a degree word here")
I("drop the lemon in the blue bowl and the lime as well",
  put(O("lemon"), in_(O("bowl", "blue"))), put(O("lime"), in_(DEST)),
  scene=S(o("lemon_1", 0.35, 0.15, "yellow"), o("lime_1", 0.35, -0.1, "green"), o("bowl_1", 0.65, 0.2, "blue"),
          o("bowl_2", 0.65, -0.2, "red")),
  out=["lemon_1", "bowl_1", "lime_1", "bowl_1"],
  note="'as well' = the same destination (README: {ref: destination}); lemon and lime are both well seen")

sec(H, "pronoun", SRC, first=101)
I("put the object you are holding into the bin",
  place(HELD, in_(O("bin"))),
  scene=S(o("apple_1", 0.4, 0.0, "red", z=0.3), o("bin_1", 0.65, -0.2, size=(0.3, 0.25, 0.3)),
          o("basket_1", 0.65, 0.25), held="apple_1"),
  out=["bin_1"],
  note="'the object you are holding' = the held object: only a place, into the one bin")
I("grab the green cup, then drop it in the sink",
  put(O("cup", "green"), in_(O("sink"))),
  scene=S(o("cup_1", 0.35, 0.2, "green"), o("cup_2", 0.35, -0.05, "white"), o("sink_1", 0.7, -0.1, size=(0.4, 0.3, 0.15), z=0.075)),
  out=["cup_1", "sink_1"],
  note="'it' after the pick is the held cup: one pick / place pair")

sec(H, "other", SRC, first=101)
I("place the green apple in the basket and put the other apple on the plate",
  put(O("apple", "green"), in_(O("basket"))), put(O("apple", other=True), on(O("plate"))),
  scene=S(o("apple_1", 0.35, 0.2, "green"), o("apple_2", 0.35, -0.05, "red"), o("basket_1", 0.7, 0.2),
          o("plate_1", 0.7, -0.25)),
  out=["apple_1", "basket_1", "apple_2", "plate_1"],
  note="'the other apple' = not the one the first put moved: apple_2")

sec(H, "cue-scope", SRC, first=101)
I("as seen from the camera, move the rightmost can onto the tray",
  put(O("can"), on(O("tray")), af=["rightmost"], cue="camera"),
  scene=S(*row("can", 3, x=0.4), o("tray_1", 0.75, 0.0)),
  out=["can_1", "tray_1"],
  note="a sentence-level camera cue on both primitives; the camera's right is +y: can_1")

sec(H, "typo", SRC, first=101)
I("pick up the ketchup bottel and place it in the basket",
  put(O("ketchup bottle"), in_(O("basket"))),
  scene=S(o("ketchup-bottle_1", 0.35, 0.15, "red", cat="ketchup bottle"), o("mustard-bottle_1", 0.35, -0.1, "yellow",
                                                                            cat="mustard bottle"),
          o("basket_1", 0.7, 0.0)),
  out=["ketchup-bottle_1", "basket_1"],
  note="typo corrected ('bottle'); the mustard bottle has another modifier")

sec(H, "unparsed", SRC, first=101)
I("place the mug on the plate with its handle facing left",
  put(O("mug"), on(O("plate")), dun=("handle facing left",)),
  scene=S(o("mug_1", 0.35, 0.1, "white"), o("cup_1", 0.35, -0.15, "white"), o("plate_1", 0.7, 0.0)),
  out=["mug_1", "defer"],
  note="the handle pose is a with-phrase of the place the program cannot carry: reported on the place, which "
       "defers; the pick of the one mug is clear")
I("grab the ripest banana and put it in the fruit bowl",
  put(O("banana"), in_(O("fruit bowl")), un=("ripest",)),
  scene=S(o("banana_1", 0.35, 0.2, "yellow"), o("banana_2", 0.35, -0.05, "yellow"),
          o("fruit-bowl_1", 0.7, 0.0, cat="fruit bowl", size=(0.25, 0.25, 0.08))),
  out=["defer"],
  note="'ripest' has no attribute key: reported on the pick, which defers (and so the place)")

sec(H, "politeness", SRC, first=101)
I("could you please put the metal spoon in the mug for me",
  put(O("spoon", m="metal"), in_(O("mug"))),
  scene=S(o("spoon_1", 0.35, 0.2, material="metal"), o("spoon_2", 0.35, 0.0, material="wood"), o("mug_1", 0.7, -0.1),
          o("cup_1", 0.7, 0.2)),
  out=["spoon_1", "mug_1"],
  note="request frame and 'for me' consumed; the metal spoon; one mug (the cup is a look-alike, as sure as the rest: "
       "no rival)")

sec(H, "plain", SRC, first=101)
I("move the ladle into the pot",
  put(O("ladle"), in_(O("pot"))),
  scene=S(o("ladle_1", 0.35, 0.15, size=(0.28, 0.08, 0.05)), o("spatula_1", 0.35, -0.1, size=(0.28, 0.08, 0.03)),
          o("pot_1", 0.7, 0.15), o("pan_1", 0.7, -0.2, size=(0.25, 0.25, 0.05))),
  out=["ladle_1", "pot_1"],
  note="one ladle, one pot; the spatula and the pan are other kinds")
I("place the purple eggplant inside the pot",
  put(O("eggplant", "purple"), in_(O("pot"))),
  scene=S(o("eggplant_1", 0.35, 0.15, "purple"), o("eggplant_2", 0.35, -0.1, "white"), o("pot_1", 0.7, 0.0)),
  out=["eggplant_1", "pot_1"],
  note="one purple eggplant; it fits the pot (7 cm side)")
I("lift the carrot and drop it onto the blue plate",
  put(O("carrot"), on(O("plate", "blue"))),
  scene=S(o("carrot_1", 0.35, 0.0, "orange"), o("plate_1", 0.7, 0.25, "blue"), o("plate_2", 0.7, -0.25, "white")),
  out=["carrot_1", "plate_1"],
  note="'lift X and drop it onto Y' = put on (README); one blue plate")
I("pick up the white mug and place it on the coaster",
  put(O("mug", "white"), on(O("coaster"))),
  scene=S(o("mug_1", 0.35, 0.2, "white"), o("mug_2", 0.35, -0.05, "black"),
          o("coaster_1", 0.7, 0.0, size=(0.1, 0.1, 0.005), receptacle=True)),
  out=["mug_1", "coaster_1"],
  note="one white mug; the coaster (a support) takes the mug's footprint")

I("pick the milk carton up and put it in the basket",
  put(O("milk carton"), in_(O("basket"))),
  scene=S(o("milk-carton_1", 0.35, 0.15, cat="milk carton", size=(0.07, 0.07, 0.2)),
          o("orange-juice-carton_1", 0.35, -0.1, cat="orange juice carton", size=(0.07, 0.07, 0.2)),
          o("basket_1", 0.7, 0.0)),
  out=["milk-carton_1", "basket_1"],
  note="the category as said; the orange juice carton has another modifier")
I("put the green block on the yellow block",
  put(O("block", "green"), on(O("block", "yellow"))),
  scene=S(o("block_1", 0.35, 0.2, "green", receptacle=True), o("block_2", 0.35, -0.05, "red", receptacle=True),
          o("block_3", 0.6, 0.1, "yellow", receptacle=True), o("block_4", 0.6, -0.2, "blue", receptacle=True)),
  out=["block_1", "block_3"],
  note="a stack: one green block onto the one yellow block")
I("set the white bowl down on the wooden tray",
  put(O("bowl", "white"), on(O("tray", m="wood"))),
  scene=S(o("bowl_1", 0.35, 0.2, "white"), o("bowl_2", 0.35, -0.05, "black"),
          o("tray_1", 0.7, 0.2, material="wood"), o("tray_2", 0.7, -0.2, material="plastic")),
  out=["bowl_1", "tray_1"],
  note="'set X down on Y' = put on (README); the wooden tray is tray_1")
I("move the banana into the blue basket",
  put(O("banana"), in_(O("basket", "blue"))),
  scene=S(o("banana_1", 0.35, 0.0, "yellow"), o("basket_1", 0.7, 0.22, "blue"), o("basket_2", 0.7, -0.22, "green")),
  out=["banana_1", "basket_1"],
  note="'move X into Y' = put in; the banana (18 x 5 cm) fits the basket's 22 cm side")

sec(H, "correction", SRC, first=101)
I("put the paper cup in the drawer, sorry, in the basket",
  put(O("cup", m="paper"), in_(O("basket"))),
  scene=S(o("cup_1", 0.35, 0.15, material="paper"), o("cup_2", 0.35, -0.1, material="plastic"),
          o("drawer_1", 0.7, 0.25, graspable=False), o("basket_1", 0.7, -0.2)),
  out=["cup_1", "basket_1"],
  note="the destination is corrected: the basket, not the drawer; 'paper' before a noun is a material (README)")

sec(H, "superlative", SRC, first=101)
I("put the smallest block on top of the largest block",
  put(O("block"), on(O("block")), af=["smallest"], daf=["largest"]),
  scene=S(o("block_1", 0.35, 0.2, "red", size=(0.04, 0.04, 0.04), receptacle=True),
          o("block_2", 0.35, 0.0, "red", size=(0.05, 0.05, 0.05), receptacle=True),
          o("block_3", 0.35, -0.2, "red", size=(0.07, 0.07, 0.07), receptacle=True)),
  out=["block_1", "block_3"],
  note="a stack: the smallest block onto the largest; 'largest' qualifies the destination")

sec(H, "ordinal", SRC, first=101)
I("put the second block from the left into the bowl",
  put(O("block"), in_(O("bowl")), af=[("leftmost", 2)]),
  scene=S(*row("block", 4, x=0.35, y0=0.3, dy=-0.2), o("bowl_1", 0.7, 0.0), cam=False),
  out=["block_2", "bowl_1"],
  note="leftmost rank 2 in the robot frame (no camera): block_2; one bowl")

sec(H, "middle", SRC, first=101)
I("put the middle cup on the saucer",
  put(O("cup"), on(O("saucer")), af=["middle"]),
  scene=S(*row("cup", 3, x=0.35), o("saucer_1", 0.7, 0.0, size=(0.15, 0.15, 0.02), receptacle=True)),
  out=["cup_2", "saucer_1"],
  note="the middle of a row of three is cup_2 in every frame; the category as said ('saucer')")

sec(H, "negation", SRC, first=101)
I("put the block that is not blue in the bin",
  put(O("block", ex=[X("blue")]), in_(O("bin"))),
  scene=S(o("block_1", 0.35, 0.15, "blue"), o("block_2", 0.35, -0.1, "yellow"),
          o("bin_1", 0.7, 0.0, size=(0.3, 0.25, 0.3))),
  out=["block_2", "bin_1"],
  note="the blue block is excluded; one block is left")

sec(H, "exclusion", SRC, first=101)
I("put every fruit but the banana into the basket",
  put(O("fruit", n="all", ex=[O("banana")]), in_(O("basket"))),
  scene=S(o("banana_1", 0.35, 0.25, "yellow"), o("apple_1", 0.35, 0.05, "red"), o("pear_1", 0.35, -0.15, "green"),
          o("basket_1", 0.7, -0.1)),
  out=[["apple_1", "pear_1"], "basket_1", ["apple_1", "pear_1"], "basket_1"],
  note="'every X but Y' = count all with Y excluded: the apple and the pear, one pair each")

sec(H, "comparative", SRC, first=101)
I("put the can that is shorter than the bottle on the plate",
  put(O("can"), on(O("plate")), A("shorter_than", O("bottle"))),
  scene=S(o("can_1", 0.35, 0.2), o("can_2", 0.35, 0.0, size=(0.066, 0.066, 0.26)), o("bottle_1", 0.35, -0.2),
          o("plate_1", 0.7, 0.0)),
  out=["can_1", "plate_1"],
  note="the bottle is 22 cm; can_1 (12 cm) is shorter, can_2 (26 cm) is not")

# ---------------------------------------------------------------------------- benchmark-paraphrase-7: deferrals
sec(H, "plain", SRC, first=101)
I("pick up the bowl and set it on the plate",
  put(O("bowl"), on(O("plate"))),
  scene=S(o("bowl_1", 0.35, 0.2, "white"), o("bowl_2", 0.35, -0.1, "white"), o("plate_1", 0.7, 0.0)),
  out=["defer"],
  note="two identical white bowls: the pick must ask")
I("put the yellow block in the drawer",
  put(O("block", "yellow"), in_(O("drawer"))),
  scene=S(o("block_1", 0.35, 0.15, "yellow"), o("block_2", 0.35, -0.1, "red"), o("box_1", 0.7, 0.0, size=(0.25, 0.2, 0.12))),
  out=["block_1", "defer"],
  note="the scene holds no drawer (only a box): the place aborts missing-anchor after the pick")
sec(H, "plural", SRC, first=101)
I("place both mugs onto the tray",
  put(O("mug", n=2), on(O("tray"))),
  scene=S(*row("mug", 3, x=0.35, colors=["white", "white", "white"]), o("tray_1", 0.72, 0.0, size=(0.4, 0.3, 0.03))),
  out=["defer"],
  note="'both' = count 2 but the scene holds three mugs: clarify (README: the stated number must match)")
sec(H, "relation", SRC, first=101)
I("place the cup to the left of the plate",
  put(O("cup"), left(O("plate"))),
  scene=S(o("cup_1", 0.35, 0.0, "white"), o("plate_1", 0.7, 0.0)),
  out=["cup_1", "defer"],
  note="one cup; the place is directional with no cue and the camera is there: the robot's left and the "
       "camera's left of the plate are on opposite sides, so the goal is not action-equivalent and the place asks")
sec(H, "frame-conflict", SRC, first=101)
I("pick up the leftmost block as seen from both the robot and the camera",
  pick(O("block"), af=["leftmost"], conflict=("robot", "camera")),
  scene=S(*row("block", 3)), out=["defer"],
  note="two viewers named for one side: frame conflict robot / camera; their lefts are different blocks")
sec(H, "correction", SRC, first=101)
I("from the camera's perspective, no, from my perspective, pick up the leftmost block",
  pick(O("block"), af=["leftmost"], cue="user"),
  scene=S(*row("block", 3), user=True), out=["block_3"],
  note="a frame corrected in passing: only the later cue holds (README), cue user; the user stands across the "
       "table, so their left is -y: block_3")
