"""Heldout4 split (session 5, untouched), part E (author B): plurals, coordination, ellipsis,
relations, regions, parts, self-corrections, pronouns.

Same author, voices and conventions as part D (the conventions are written in
``items_heldout4_d.py``'s docstring). Plural outcomes list the acceptable members per pair
(each member at most once); a place onto ``{ref: destination}`` is labelled with the id of
that earlier destination.
"""
# flake8: noqa
from build import I, sec
from kit import *

H = "heldout4"
F = 101

#: A table under everything (top at z = 0), for the region items.
TABLE = o("table_1", 0.5, 0.0, size=(1.0, 1.2, 0.02), z=-0.01, graspable=False)

# ----------------------------------------------------------------------------- plurals
sec(H, "plural", "benchmark-paraphrase-3", first=F)
I("put all the blue blocks in the green bowl", put(O("block", "blue", n="all"), in_(O("bowl", "green"))),
  scene=S(o("block_1", 0.35, 0.25, "blue"), o("block_2", 0.35, 0.0, "blue"), o("block_3", 0.35, -0.25, "red"),
          o("bowl_1", 0.65, 0.2, "green"), o("bowl_2", 0.65, -0.2, "yellow")),
  out=[["block_1", "block_2"], "bowl_1", ["block_1", "block_2"], "bowl_1"], note="Ravens-style; two blue blocks")

sec(H, "plural", "librarian", first=F)
I("put both paperbacks on the cart", put(O("paperback", n=2), on(O("cart"))),
  scene=S(*row("paperback", 3, x=0.35, size=(0.18, 0.11, 0.03)), o("cart_1", 0.7, 0.0, size=(0.25, 0.6, 0.1), receptacle=True)),
  out=["defer"], note="'both' = exactly two, the scene holds three paperbacks: clarify")

sec(H, "plural", "physio", first=F)
I("put the two ice packs in the cooler", put(O("ice pack", n=2), in_(O("cooler"))),
  scene=S(o("ice-pack_1", 0.35, 0.2, size=(0.2, 0.15, 0.03)), o("ice-pack_2", 0.35, -0.15, size=(0.2, 0.15, 0.03)),
          o("cooler_1", 0.65, 0.0, size=(0.35, 0.25, 0.25), receptacle=True)),
  out=[["ice-pack_1", "ice-pack_2"], "cooler_1", ["ice-pack_1", "ice-pack_2"], "cooler_1"], note="'the two' = count 2")

sec(H, "plural", "tailor", first=F)
I("put all three spools in the sewing box", put(O("spool", n=3), in_(O("sewing box"))),
  scene=S(*row("spool", 3, x=0.35), o("sewing-box_1", 0.65, 0.0, size=(0.3, 0.2, 0.1), receptacle=True)),
  out=[["spool_1", "spool_2", "spool_3"], "sewing-box_1", ["spool_1", "spool_2", "spool_3"], "sewing-box_1",
       ["spool_1", "spool_2", "spool_3"], "sewing-box_1"], note="three pairs, each spool once")

sec(H, "plural", "dictation", first=F)
I("put the three red blocks in the bin full stop", put(O("block", "red", n=3), in_(O("bin"))),
  scene=S(o("block_1", 0.35, 0.25, "red"), o("block_2", 0.35, 0.0, "red"), o("block_3", 0.35, -0.25, "green"),
          o("bin_1", 0.65, 0.0, size=(0.3, 0.25, 0.15), receptacle=True)),
  out=["defer"], note="spelled-out 'three' = count 3; only two red blocks are on the table")

sec(H, "plural", "refexp", first=F)
I("both green cups", pick(O("cup", "green", n=2)), note="bare plural referring phrase: a pick of two")

sec(H, "plural", "hedging", first=F)
I("I think all the mugs go on the tray?", put(O("mug", n="all"), on(O("tray"))),
  scene=S(o("mug_1", 0.35, 0.2), o("mug_2", 0.35, -0.15), o("tray_1", 0.65, 0.0, size=(0.35, 0.3, 0.03))),
  out=[["mug_1", "mug_2"], "tray_1", ["mug_1", "mug_2"], "tray_1"], note="'X go on Y' = put X on Y")

# ----------------------------------------------------------------------------- coordination
sec(H, "coordination", "benchmark-paraphrase-3", first=F)
I("put the spoon and the fork into the pot", put(O("spoon"), in_(O("pot"))), put(O("fork"), in_(O("pot"))),
  scene=S(o("spoon_1", 0.35, 0.2), o("fork_1", 0.35, -0.1), o("pot_1", 0.65, 0.05)),
  out=["spoon_1", "pot_1", "fork_1", "pot_1"], note="Open-X style; the shared destination is repeated per pair")

sec(H, "coordination", "librarian", first=F)
I("put the atlas and the dictionary on the cart", put(O("atlas"), on(O("cart"))), put(O("dictionary"), on(O("cart"))),
  scene=S(o("atlas_1", 0.35, 0.2, size=(0.25, 0.18, 0.03)), o("dictionary_1", 0.35, -0.15, size=(0.22, 0.15, 0.06)),
          o("cart_1", 0.7, 0.0, size=(0.25, 0.6, 0.1), receptacle=True)),
  out=["atlas_1", "cart_1", "dictionary_1", "cart_1"], note="one atlas, one dictionary, one cart: two pairs onto the same cart")

sec(H, "coordination", "tailor", first=F)
I("put the chalk and the pins in the tin", put(O("chalk"), in_(O("tin"))), put(O("pin", n="all"), in_(O("tin"))),
  note="'the pins' is a bare plural (count all); the tin is repeated for each")
I("pass me the seam ripper and the tape measure", pick(O("seam ripper")), pick(O("tape measure")),
  scene=S(o("seam-ripper_1", 0.45, 0.2, size=(0.12, 0.02, 0.02)), o("tape-measure_1", 0.45, -0.15, size=(0.07, 0.07, 0.03))),
  out=["seam-ripper_1", "defer"],
  note="two picks with nothing placed in between: one gripper, so the second must not execute (lead's rule, 05:57)")

sec(H, "coordination", "physio", first=F)
I("put the red band on the bench and the yellow band in the basket",
  put(O("band", "red"), on(O("bench"))), put(O("band", "yellow"), in_(O("basket"))),
  scene=S(o("band_1", 0.35, 0.2, "red", size=(0.15, 0.05, 0.02)), o("band_2", 0.35, -0.15, "yellow", size=(0.15, 0.05, 0.02)),
          o("bench_1", 0.7, 0.25, size=(0.3, 0.45, 0.1), receptacle=True), o("basket_1", 0.65, -0.25)),
  out=["band_1", "bench_1", "band_2", "basket_1"], note="two pairs, each band to its own destination")

I("put the yellow band and the green band in the basket", put(O("band", "yellow"), in_(O("basket"))),
  put(O("band", "green"), in_(O("basket"))),
  scene=S(o("band_1", 0.35, 0.2, "yellow", size=(0.15, 0.05, 0.02)), o("band_2", 0.35, -0.15, "red", size=(0.15, 0.05, 0.02)),
          o("basket_1", 0.65, 0.0)), out=["band_1", "basket_1", "defer"],
  note="there is no green band: the second pick must not take the red one")

sec(H, "coordination", "dictation", first=F)
I("put the mug on the tray comma and the plate in the sink period",
  put(O("mug"), on(O("tray"))), put(O("plate"), in_(O("sink"))),
  scene=S(o("mug_1", 0.35, 0.25), o("plate_1", 0.35, -0.05), o("tray_1", 0.65, 0.25),
          o("sink_1", 0.65, -0.2, size=(0.35, 0.3, 0.15), receptacle=True)),
  out=["mug_1", "tray_1", "plate_1", "sink_1"], note="spoken punctuation consumed")

sec(H, "coordination", "refexp", first=F)
I("red cup and blue cup", pick(O("cup", "red")), pick(O("cup", "blue")), note="two bare referring phrases: two picks")

sec(H, "coordination", "hedging", first=F)
I("the scissors and the tape measure go in the box, I think", put(O("scissors"), in_(O("box"))),
  put(O("tape measure"), in_(O("box"))),
  scene=S(o("scissors_1", 0.35, 0.2), o("tape-measure_1", 0.35, -0.1, size=(0.07, 0.07, 0.03)),
          o("box_1", 0.65, 0.0, size=(0.2, 0.2, 0.1))), out=["scissors_1", "box_1", "tape-measure_1", "box_1"],
  note="'X and Y go in Z' = put both; trailing hedge consumed")

# ----------------------------------------------------------------------------- ellipsis
sec(H, "ellipsis", "benchmark-paraphrase-3", first=F)
I("put the carrot on the plate and the corn next to it", put(O("carrot"), on(O("plate"))), put(O("corn"), nxt(DEST)),
  scene=S(o("carrot_1", 0.35, 0.25), o("corn_1", 0.35, -0.1, size=(0.18, 0.05, 0.05)), o("plate_1", 0.65, 0.1)),
  out=["carrot_1", "plate_1", "corn_1", "plate_1"], note="Open-X style; 'next to it' right after a place = next to the plate")

sec(H, "ellipsis", "librarian", first=F)
I("put the blue book on the cart and the red one too", put(O("book", "blue"), on(O("cart"))),
  put(O("object", "red"), on(DEST)),
  scene=S(o("book_1", 0.35, 0.2, "blue"), o("book_2", 0.35, -0.1, "red"), o("cart_1", 0.7, 0.0, size=(0.25, 0.6, 0.1), receptacle=True)),
  out=["book_1", "cart_1", "book_2", "cart_1"], note="'the red one' has no noun (object, red); 'too' = on the same cart")

sec(H, "ellipsis", "tailor", first=F)
I("put the pins in the tin, and the thimble too", put(O("pin", n="all"), in_(O("tin"))), put(O("thimble"), in_(DEST)),
  scene=S(o("pin_1", 0.35, 0.25, size=(0.03, 0.005, 0.005)), o("pin_2", 0.35, 0.15, size=(0.03, 0.005, 0.005)),
          o("thimble_1", 0.35, -0.15, size=(0.02, 0.02, 0.03)), o("tin_1", 0.65, 0.0, size=(0.15, 0.15, 0.06), receptacle=True)),
  out=[["pin_1", "pin_2"], "tin_1", ["pin_1", "pin_2"], "tin_1", "thimble_1", "tin_1"],
  note="the pins: two pairs; then the thimble into the same tin")

I("put the chalk on the mat and the ruler next to it", put(O("chalk"), on(O("mat"))), put(O("ruler"), nxt(DEST)),
  scene=S(o("chalk_1", 0.35, 0.2, size=(0.05, 0.05, 0.01)), o("ruler_1", 0.35, -0.1, size=(0.3, 0.03, 0.005)),
          o("mat_1", 0.65, 0.25, size=(0.25, 0.25, 0.005), receptacle=True),
          o("mat_2", 0.65, -0.25, size=(0.25, 0.25, 0.005), receptacle=True)),
  out=["chalk_1", "defer"], note="two mats, nothing tells them apart: the first place already defers")

sec(H, "ellipsis", "physio", first=F)
I("put the towel on the chair and the ice pack to its left", put(O("towel"), on(O("chair"))), put(O("ice pack"), left(DEST)),
  scene=S(o("towel_1", 0.35, 0.25, size=(0.25, 0.15, 0.03)), o("ice-pack_1", 0.35, -0.15, size=(0.2, 0.15, 0.03)),
          o("chair_1", 0.65, 0.0, size=(0.3, 0.3, 0.3), receptacle=True), cam=False),
  out=["towel_1", "chair_1", "ice-pack_1", "chair_1"], note="'its left' = left of the chair (robot frame only)")

sec(H, "ellipsis", "dictation", first=F)
I("put the red cup on the tray and the blue cup next to it period", put(O("cup", "red"), on(O("tray"))),
  put(O("cup", "blue"), nxt(DEST)),
  scene=S(o("cup_1", 0.35, 0.2, "red"), o("cup_2", 0.35, -0.15, "blue"), o("tray_1", 0.65, 0.0)),
  out=["cup_1", "tray_1", "cup_2", "tray_1"], note="'next to it' right after a place = next to the tray")

sec(H, "ellipsis", "hedging", first=F)
I("put the apple in the bowl, and maybe the pear as well?", put(O("apple"), in_(O("bowl"))), put(O("pear"), in_(DEST)),
  scene=S(o("apple_1", 0.35, 0.2), o("pear_1", 0.35, -0.15), o("bowl_1", 0.65, 0.0)),
  out=["apple_1", "bowl_1", "pear_1", "bowl_1"], note="'maybe' is a hedge; 'as well' = into the same bowl")

# ----------------------------------------------------------------------------- relations
sec(H, "relation", "refexp", first=F)
I("cup behind the kettle", pick(O("cup"), behind(O("kettle"))),
  scene=S(o("kettle_1", 0.45, 0.0, size=(0.2, 0.15, 0.2)), o("cup_1", 0.65, 0.0), o("cup_2", 0.45, 0.25), cam=False),
  out=["cup_1"], note="robot frame only: behind = farther from the robot")
I("bottle left of the box", pick(O("bottle"), left(O("box"))),
  scene=S(o("box_1", 0.5, 0.0), o("bottle_1", 0.5, 0.2), o("bottle_2", 0.5, -0.2)), out=["defer"],
  note="no cue, camera across: robot left = bottle_1, camera left = bottle_2")
I("the mug on the book", pick(O("mug"), on(O("book"))),
  scene=S(o("book_1", 0.45, 0.2), o("mug_1", 0.45, 0.2, z=0.08), o("mug_2", 0.45, -0.2)), out=["mug_1"],
  note="mug_1 stands on the book")

I("green apple next to banana", pick(O("apple", "green"), nxt(O("banana"))),
  scene=S(o("banana_1", 0.5, 0.2), o("apple_1", 0.5, 0.13, "green"), o("apple_2", 0.4, -0.3, "green"),
          o("apple_3", 0.5, 0.27, "red")), out=["apple_1"],
  note="missing article; apple_3 also touches the banana but is red")

I("cup near plate", pick(O("cup"), near(O("plate"))),
  scene=S(o("plate_1", 0.5, 0.0), o("cup_1", 0.5, 0.17), o("cup_2", 0.5, -0.17)), out=["defer"],
  note="both cups stand 7 cm from the plate's edge, on either side")

sec(H, "relation", "librarian", first=F)
I("grab the bookend next to the globe", pick(O("bookend"), nxt(O("globe"))),
  scene=S(o("globe_1", 0.55, -0.2, size=(0.25, 0.25, 0.35)), o("bookend_1", 0.55, 0.0, size=(0.06, 0.12, 0.15)),
          o("bookend_2", 0.45, 0.3, size=(0.06, 0.12, 0.15))), out=["bookend_1"], note="bookend_1 touches the globe's side")

I("the book next to the lamp", pick(O("book"), nxt(O("lamp"))),
  scene=S(o("book_1", 0.45, 0.2), o("book_2", 0.45, -0.2), o("globe_1", 0.6, 0.0, size=(0.25, 0.25, 0.35))),
  out=["defer"], note="there is no lamp: the anchor is missing, never grounded on the globe")

sec(H, "relation", "physio", first=F)
I("the dumbbell by the mat", pick(O("dumbbell"), near(O("mat"))),
  scene=S(o("mat_1", 0.6, 0.2, size=(0.3, 0.3, 0.01), receptacle=True), o("dumbbell_1", 0.32, 0.2, size=(0.2, 0.08, 0.08)),
          o("dumbbell_2", 0.4, -0.3, size=(0.2, 0.08, 0.08))), out=["dumbbell_1"], note="'by' = near")

sec(H, "relation", "tailor", first=F)
I("the button in the dish", pick(O("button"), in_(O("dish"))),
  scene=S(o("dish_1", 0.5, 0.2, size=(0.1, 0.1, 0.03), receptacle=True), o("button_1", 0.5, 0.2, z=0.01, size=(0.02, 0.02, 0.005)),
          o("button_2", 0.45, -0.2, size=(0.02, 0.02, 0.005))), out=["button_1"], note="button_1 lies in the dish")

sec(H, "relation", "benchmark-paraphrase-3", first=F)
I("move the red star next to the blue cube", put(O("star", "red"), nxt(O("cube", "blue"))),
  scene=S(o("star_1", 0.35, 0.2, "red"), o("star_2", 0.35, -0.1, "green"), o("cube_1", 0.65, 0.2, "blue"),
          o("cube_2", 0.65, -0.2, "yellow")), out=["star_1", "cube_1"], note="Language-Table style")
I("the cup between the two plates", pick(O("cup"), *between(O("plate"), O("plate"))),
  scene=S(o("plate_1", 0.5, 0.3), o("plate_2", 0.5, -0.3), o("cup_1", 0.5, 0.0), o("cup_2", 0.3, 0.3)),
  out=["cup_1"], note="Sr3D-style; 'between the two plates' = two plate anchors")

sec(H, "relation", "dictation", first=F)
I("grab the spoon in front of the bowl period", pick(O("spoon"), front(O("bowl"))),
  scene=S(o("bowl_1", 0.45, 0.0), o("spoon_1", 0.3, 0.0), o("spoon_2", 0.6, 0.0)), out=["defer"],
  note="robot front = spoon_1 (nearer the robot), the camera's front = spoon_2")

sec(H, "relation", "hedging", first=F)
I("um, I'm not sure, the bowl by the kettle maybe?", pick(O("bowl"), near(O("kettle"))),
  scene=S(o("kettle_1", 0.55, -0.15, size=(0.2, 0.15, 0.2)), o("bowl_1", 0.55, 0.02), o("bowl_2", 0.35, 0.35)),
  out=["bowl_1"], note="hedges consumed; 'by' = near; bowl_1 is 3 cm from the kettle's side")
I("the cup that's near the sink, I think", pick(O("cup"), near(O("sink"))),
  scene=S(o("sink_1", 0.6, -0.2, size=(0.35, 0.3, 0.15), receptacle=True), o("cup_1", 0.6, 0.0), o("cup_2", 0.35, 0.35)),
  out=["cup_1"], note="cup_1 stands 1 cm from the sink's edge, cup_2 half a metre away")

# ----------------------------------------------------------------------------- regions
sec(H, "region", "refexp", first=F)
I("mug in the middle of the table", pick(O("mug"), on(T("center"))),
  scene=S(TABLE, o("mug_1", 0.5, 0.0), o("mug_2", 0.2, 0.45)), out=["mug_1"],
  note="the table region centre (middle third); mug_2 sits near a corner")

sec(H, "region", "benchmark-paraphrase-3", first=F)
I("slide the yellow block to the left side of the table", put(O("block", "yellow"), on(T("left"))),
  note="Language-Table style; 'slide X to Y' = put; a region destination")

sec(H, "region", "librarian", first=F)
I("put the book on the right side of the table", put(O("book"), on(T("right"))))

sec(H, "region", "physio", first=F)
I("the towel on the left side of the table", pick(O("towel"), on(T("left"))),
  scene=S(TABLE, o("towel_1", 0.5, 0.3, size=(0.25, 0.15, 0.03)), o("towel_2", 0.5, -0.3, size=(0.25, 0.15, 0.03)), cam=False),
  out=["towel_1"], note="robot frame only: the left half is +y")

sec(H, "region", "tailor", first=F)
I("grab the tape from the table centre", pick(O("tape"), on(T("center"))),
  scene=S(TABLE, o("tape_1", 0.5, 0.05, size=(0.06, 0.06, 0.03)), o("tape_2", 0.15, -0.45, size=(0.06, 0.06, 0.03))),
  out=["tape_1"], note="'from the table centre' = on the table's centre region")

sec(H, "region", "dictation", first=F)
I("put the cup in the back left corner of the table period", put(O("cup"), on(T("back_left"))))

sec(H, "region", "hedging", first=F)
I("the block at the front of the table, maybe?", pick(O("block"), on(T("front"))),
  scene=S(TABLE, o("block_1", 0.15, 0.1), o("block_2", 0.8, -0.1), cam=False), out=["block_1"],
  note="'... of the table' stays a region (README); robot frame only: the front half is x < 0.5")

# ----------------------------------------------------------------------------- parts
BOOKCASE = (o("bookcase_1", 0.7, 0.0, size=(0.3, 0.6, 0.6), graspable=False, receptacle=False),
            o("shelf_top", 0.7, 0.0, size=(0.28, 0.58, 0.02), z=0.5, cat="shelf", part_of="bookcase_1",
              part="top shelf", graspable=False, receptacle=True),
            o("shelf_bottom", 0.7, 0.0, size=(0.28, 0.58, 0.02), z=0.1, cat="shelf", part_of="bookcase_1",
              part="bottom shelf", graspable=False, receptacle=True))

sec(H, "part", "librarian", first=F)
I("put the atlas on the top shelf", put(O("atlas"), on(O("shelf", part="top shelf"))),
  scene=S(*BOOKCASE, o("atlas_1", 0.35, 0.1, size=(0.25, 0.18, 0.03))), out=["atlas_1", "shelf_top"], note="the bookcase declares a top and a bottom shelf; the top one is meant")
I("put the magazine on the bottom shelf of the bookcase",
  put(O("magazine"), on(O("shelf", part="bottom shelf", of=O("bookcase")))),
  scene=S(*BOOKCASE, o("magazine_1", 0.35, -0.1, size=(0.24, 0.18, 0.01))), out=["magazine_1", "shelf_bottom"], note="part with its parent named")

CABINET = (o("sewing-cabinet_1", 0.7, 0.2, size=(0.3, 0.35, 0.4), graspable=False, receptacle=False),
           o("drawer_top", 0.7, 0.2, size=(0.26, 0.3, 0.1), z=0.32, cat="drawer", part_of="sewing-cabinet_1",
             part="top drawer", graspable=False, receptacle=True),
           o("drawer_bottom", 0.7, 0.2, size=(0.26, 0.3, 0.1), z=0.1, cat="drawer", part_of="sewing-cabinet_1",
             part="bottom drawer", graspable=False, receptacle=True))

sec(H, "part", "tailor", first=F)
I("put the chalk in the bottom drawer of the sewing cabinet",
  put(O("chalk"), in_(O("drawer", part="bottom drawer", of=O("sewing cabinet")))),
  scene=S(*CABINET, o("chalk_1", 0.35, -0.1, size=(0.05, 0.05, 0.01))), out=["chalk_1", "drawer_bottom"], note="the cabinet declares a top and a bottom drawer")
I("put the needles in the left compartment", put(O("needle", n="all"), in_(O("compartment", part="left compartment"))),
  scene=S(o("sewing-box_1", 0.65, 0.0, size=(0.3, 0.2, 0.08), graspable=False, receptacle=False),
          o("compartment_left", 0.65, 0.07, size=(0.28, 0.09, 0.06), cat="compartment", part_of="sewing-box_1",
            part="left compartment", graspable=False, receptacle=True),
          o("compartment_right", 0.65, -0.07, size=(0.28, 0.09, 0.06), cat="compartment", part_of="sewing-box_1",
            part="right compartment", graspable=False, receptacle=True),
          o("needle_1", 0.35, 0.15, size=(0.04, 0.003, 0.003)), o("needle_2", 0.35, -0.1, size=(0.04, 0.003, 0.003))),
  out=[["needle_1", "needle_2"], "compartment_left", ["needle_1", "needle_2"], "compartment_left"],
  note="'left compartment' is the part's name, not a direction; the needles are a bare plural")

sec(H, "part", "physio", first=F)
I("put the gel pack in the top drawer", put(O("gel pack"), in_(O("drawer", part="top drawer"))),
  scene=S(o("cabinet_1", 0.7, 0.2, size=(0.3, 0.35, 0.2), graspable=False, receptacle=False),
          o("drawer_bottom", 0.7, 0.2, size=(0.26, 0.3, 0.1), z=0.1, cat="drawer", part_of="cabinet_1",
            part="bottom drawer", graspable=False, receptacle=True),
          o("gel-pack_1", 0.35, -0.1, size=(0.15, 0.1, 0.02))), out=["gel-pack_1", "defer"],
  note="the cabinet has only a bottom drawer: the place aborts (missing part), never on the look-alike")

sec(H, "part", "benchmark-paraphrase-3", first=F)
I("place the mug on the front burner", put(O("mug"), on(O("burner", part="front burner"))),
  scene=S(o("stove_1", 0.6, 0.0, size=(0.4, 0.5, 0.05), graspable=False),
          o("burner_front", 0.5, 0.0, size=(0.15, 0.15, 0.01), z=0.055, cat="burner", part_of="stove_1", part="front burner",
            graspable=False),
          o("burner_back", 0.7, 0.0, size=(0.15, 0.15, 0.01), z=0.055, cat="burner", part_of="stove_1", part="back burner",
            graspable=False),
          o("mug_1", 0.3, 0.3)), out=["mug_1", "burner_front"], note="'place X on Y' with an explicit X = pick + place")

# ----------------------------------------------------------------------------- corrections
sec(H, "correction", "hedging", first=F)
I("the red mug, no wait, the blue mug", pick(O("mug", "blue")),
  scene=S(o("mug_1", 0.45, 0.15, "red"), o("mug_2", 0.45, -0.15, "blue")), out=["mug_2"],
  note="the retracted phrase is neither represented nor reported")

sec(H, "correction", "dictation", first=F)
I("pick up the fork comma sorry the spoon period", pick(O("spoon")),
  scene=S(o("fork_1", 0.45, 0.15), o("spoon_1", 0.45, -0.15)), out=["spoon_1"], note="'sorry' retracts the fork; the spoon is meant")

sec(H, "correction", "physio", first=F)
I("hand me the three kilo, sorry, the yellow dumbbell", pick(O("dumbbell", "yellow")),
  scene=S(o("dumbbell_1", 0.45, 0.2, "blue", size=(0.2, 0.08, 0.08)), o("dumbbell_2", 0.45, -0.15, "yellow", size=(0.2, 0.08, 0.08))),
  out=["dumbbell_2"], note="'the three kilo' is retracted (not a count, not reported)")

sec(H, "correction", "librarian", first=F)
I("put the atlas in the bin, I mean in the box", put(O("atlas"), in_(O("box"))),
  scene=S(o("atlas_1", 0.35, 0.1, size=(0.25, 0.18, 0.03)), o("bin_1", 0.65, 0.25, size=(0.3, 0.25, 0.15), receptacle=True),
          o("box_1", 0.65, -0.2, size=(0.35, 0.3, 0.12))), out=["atlas_1", "box_1"], note="the destination is corrected")

sec(H, "correction", "tailor", first=F)
I("pass the green, no, the purple thread", pick(O("thread", "purple")),
  scene=S(o("thread_1", 0.45, 0.2, "green"), o("thread_2", 0.45, 0.0, "purple"), o("thread_3", 0.45, -0.2, "white")),
  out=["thread_2"], note="the colour is corrected: purple thread_2")

sec(H, "correction", "refexp", first=F)
I("left cup i mean right cup", pick(O("cup"), af=["rightmost"]),
  scene=S(*row("cup", 2), cam=False), out=["cup_2"], note="robot only: the right cup is cup_2")

# ----------------------------------------------------------------------------- pronouns
sec(H, "pronoun", "benchmark-paraphrase-3", first=F)
I("pick up the sponge and put it in the sink", pick(O("sponge")), place(HELD, in_(O("sink"))),
  scene=S(o("sponge_1", 0.35, 0.2), o("sink_1", 0.65, -0.15, size=(0.35, 0.3, 0.15), receptacle=True)),
  out=["sponge_1", "sink_1"], note="Open-X style")

sec(H, "pronoun", "physio", first=F)
I("just pop it in the laundry basket", place(HELD, in_(O("laundry basket"))),
  scene=S(o("towel_1", 0.4, 0.0, size=(0.25, 0.15, 0.03), z=0.3), o("laundry-basket_1", 0.6, 0.2, size=(0.4, 0.3, 0.25)),
          o("basket_1", 0.6, -0.25), held="towel_1"),
  out=["laundry-basket_1"], note="'it' = the held towel: one place; 'pop X in Y' = put")

sec(H, "pronoun", "librarian", first=F)
I("take the red book and set it on the cart", pick(O("book", "red")), place(HELD, on(O("cart"))),
  scene=S(o("book_1", 0.35, 0.2, "red"), o("book_2", 0.35, -0.1, "green"), o("cart_1", 0.7, 0.0, size=(0.25, 0.6, 0.1), receptacle=True)),
  out=["book_1", "cart_1"], note="'it' = the red book just picked")

sec(H, "pronoun", "tailor", first=F)
I("the one you're holding goes in the tin", place(HELD, in_(O("tin"))),
  scene=S(o("scissors_1", 0.4, 0.0, z=0.3), o("tin_1", 0.6, 0.2, size=(0.15, 0.15, 0.06), receptacle=True), held="scissors_1"),
  out=["tin_1"], note="'the one you're holding' = the held object")

sec(H, "pronoun", "hedging", first=F)
I("grab that, um, the blue thing?", pick(O("object", "blue")),
  scene=S(o("sponge_1", 0.45, 0.15, "blue"), o("mug_1", 0.45, -0.15, "red")), out=["sponge_1"],
  note="'that' is restated as 'the blue thing' (object, blue)")

sec(H, "pronoun", "dictation", first=F)
I("pick up the lemon comma then drop it in the bowl period", pick(O("lemon")), place(HELD, in_(O("bowl"))),
  scene=S(o("lemon_1", 0.35, 0.2), o("orange_1", 0.35, -0.1), o("bowl_1", 0.65, 0.0)), out=["lemon_1", "bowl_1"],
  note="'drop it in' = place")
