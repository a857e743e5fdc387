"""Heldout5 split (session 5, untouched), part B (author F6, ids 001-099): plurals,
coordination, ellipsis, relations, regions, parts, pronouns, verbs, cue scope, frame
conflicts. Voices and conventions: see items_heldout5_a.py's docstring.
"""
# flake8: noqa
from build import I, sec
from kit import *

H = "heldout5"

RING = (0.025, 0.025, 0.01)
BEAD = (0.014, 0.014, 0.014)
SCREW = (0.025, 0.008, 0.008)
LOAF = (0.22, 0.11, 0.09)
STEM = (0.45, 0.02, 0.02)
TOY = (0.08, 0.08, 0.06)
PBOWL = (0.15, 0.15, 0.06)
BUCKET = (0.22, 0.22, 0.28)
JAR = (0.09, 0.09, 0.12)
TRAY = (0.3, 0.22, 0.02)
MUG_ = (0.09, 0.09, 0.1)
TABLE = o("table_1", 0.55, 0.0, size=(0.8, 1.2, 0.02), z=-0.01, graspable=False)

# --------------------------------------------------------------- plurals
sec(H, "plural", "jeweller")
I("put the pearls in the ring dish", pick(O("pearl", n="all")), place(HELD, in_(O("ring dish"))),
  scene=S(o("pearl_1", 0.4, 0.1, "white", size=BEAD), o("pearl_2", 0.4, -0.05, "white", size=BEAD),
          o("ring-dish_1", 0.6, 0.0, size=(0.1, 0.1, 0.02), receptacle=True)),
  out=[["pearl_1", "pearl_2"], "ring-dish_1", ["pearl_1", "pearl_2"], "ring-dish_1"],
  note="bare plural = all; one pick/place pair per member")
I("gimme the two rings off the display", pick(O("ring", n=2), on(O("display"))),
  scene=S(o("display_1", 0.5, 0.0, size=(0.3, 0.4, 0.05), receptacle=True),
          o("ring_1", 0.5, 0.12, size=RING, z=0.055), o("ring_2", 0.5, 0.0, size=RING, z=0.055),
          o("ring_3", 0.5, -0.12, size=RING, z=0.055)), out=["defer"],
  note="three rings on the display, 'the two' says two: the count does not match -> clarify")

sec(H, "plural", "electronics-repair")
I("drop both capacitors into the tray", pick(O("capacitor", n=2)), place(HELD, in_(O("tray"))),
  scene=S(o("capacitor_1", 0.4, 0.15, size=(0.01, 0.01, 0.02)), o("capacitor_2", 0.4, 0.0, size=(0.01, 0.01, 0.02)),
          o("tray_1", 0.65, -0.2, size=TRAY)),
  out=[["capacitor_1", "capacitor_2"], "tray_1", ["capacitor_1", "capacitor_2"], "tray_1"],
  note="both = count 2; 'into' = in")

sec(H, "plural", "florist")
I("grab the three lilies for me", pick(O("lily", n=3)),
  scene=S(o("lily_1", 0.45, 0.25, "white", size=STEM), o("lily_2", 0.45, 0.1, "white", size=STEM),
          o("lily_3", 0.45, -0.05, "white", size=STEM)),
  out=[["lily_1", "lily_2", "lily_3"], "defer"],
  note="one gripper (lead, session 5): a plural pick with no place -> the first member, then defer")

sec(H, "plural", "bakery")
I("put all the baguettes on the cooling rack", pick(O("baguette", n="all")), place(HELD, on(O("cooling rack"))),
  scene=S(o("baguette_1", 0.35, 0.15, size=(0.6, 0.07, 0.07)), o("baguette_2", 0.35, 0.0, size=(0.6, 0.07, 0.07)),
          o("cooling-rack_1", 0.55, -0.35, size=(0.7, 0.25, 0.03), receptacle=True)),
  out=[["baguette_1", "baguette_2"], "cooling-rack_1", ["baguette_1", "baguette_2"], "cooling-rack_1"],
  note="the rack's top (0.7 x 0.25) holds a baguette's whole footprint")

sec(H, "plural", "pet-shop")
I("put both hamster balls in the cage", pick(O("hamster ball", n=2)), place(HELD, in_(O("cage"))),
  scene=S(o("hamster-ball_1", 0.35, 0.2, size=(0.12, 0.12, 0.12)), o("hamster-ball_2", 0.35, 0.0, size=(0.12, 0.12, 0.12)),
          o("cage_1", 0.65, -0.2, size=(0.4, 0.3, 0.25), receptacle=True)),
  out=[["hamster-ball_1", "hamster-ball_2"], "cage_1", ["hamster-ball_1", "hamster-ball_2"], "cage_1"],
  note="'hamster ball' is one compound name")

sec(H, "plural", "blind-user")
I("the two jars I mentioned, put them on the tray", pick(O("jar", n=2), un=["mentioned"]), place(HELD, on(O("tray"))),
  scene=S(o("jar_1", 0.4, 0.2, size=JAR), o("jar_2", 0.4, 0.0, size=JAR), o("tray_1", 0.65, -0.2, size=TRAY), user=True),
  out=["defer"], note="'I mentioned' (what was said earlier) is reported: the pick never executes; 'them' = held")

# --------------------------------------------------------------- coordination
sec(H, "coordination", "jeweller")
I("put the clasp and the chain in the box", put(O("clasp"), in_(O("box"))), put(O("chain"), in_(O("box"))),
  scene=S(o("clasp_1", 0.4, 0.15, size=(0.015, 0.01, 0.005)), o("chain_1", 0.4, -0.05, size=(0.06, 0.04, 0.01)),
          o("box_1", 0.65, 0.0, size=(0.1, 0.08, 0.04), receptacle=True)),
  out=["clasp_1", "box_1", "chain_1", "box_1"],
  note="coordination expands into two pick/place pairs, each with the stated destination")

sec(H, "coordination", "electronics-repair")
I("grab the multimeter and the flux pen", pick(O("multimeter")), pick(O("flux pen")),
  scene=S(o("multimeter_1", 0.45, 0.2, size=(0.08, 0.15, 0.04)), o("flux-pen_1", 0.45, -0.15, size=(0.13, 0.015, 0.015))),
  out=["multimeter_1", "defer"], note="one gripper: the second pick with nothing placed does not execute")

sec(H, "coordination", "florist")
I("put the rose and the fern in the tall bucket", put(O("rose"), in_(O("bucket", s="large"))),
  put(O("fern"), in_(O("bucket", s="large"))),
  scene=S(o("rose_1", 0.35, 0.25, "pink", size=STEM), o("fern_1", 0.35, 0.1, "green", size=STEM),
          o("bucket_1", 0.7, 0.1, size=(0.22, 0.22, 0.4), size_attr="large"),
          o("bucket_2", 0.7, -0.25, size=(0.2, 0.2, 0.2), size_attr="small")),
  out=["rose_1", "bucket_1", "fern_1", "bucket_1"], note="'tall' = large (lexicon)")

sec(H, "coordination", "bakery")
I("loaf goes on the tray and the tin in the sink please", put(O("loaf"), on(O("tray"))), put(O("tin"), in_(O("sink"))),
  scene=S(o("bread_1", 0.35, 0.3, size=LOAF), o("tin_1", 0.35, 0.0, size=(0.24, 0.13, 0.08)),
          o("tray_1", 0.7, 0.3, size=(0.35, 0.25, 0.02)), o("sink_1", 0.65, -0.3, size=(0.4, 0.35, 0.2), z=0.1, receptacle=True)),
  out=["bread_1", "tray_1", "tin_1", "sink_1"],
  note="'X goes on Y' = put; the second clause shares the verb; loaf = bread")

sec(H, "coordination", "pet-shop")
I("pop the bone and the ball in the basket", put(O("bone"), in_(O("basket"))), put(O("ball"), in_(O("basket"))),
  scene=S(o("bone_1", 0.35, 0.2, size=(0.12, 0.04, 0.03)), o("ball_1", 0.35, 0.0, size=(0.06, 0.06, 0.06)),
          o("basket_1", 0.65, -0.2)),
  out=["bone_1", "basket_1", "ball_1", "basket_1"], note="'pop X in Y' = put")

sec(H, "coordination", "blind-user")
I("bring me the mug, then put the jar on the tray", pick(O("mug")), put(O("jar"), on(O("tray"))),
  scene=S(o("mug_1", 0.4, 0.25, size=(0.09, 0.09, 0.1)), o("jar_1", 0.4, 0.0, size=JAR),
          o("tray_1", 0.65, -0.25, size=TRAY), user=True),
  out=["mug_1", "defer"], note="'bring me' = a pick (handing over); the jar pick comes while the mug is held: defer")

# --------------------------------------------------------------- ellipsis
sec(H, "ellipsis", "jeweller")
I("put the gold ring in the pouch, and the silver one too", put(O("ring", c="gold"), in_(O("pouch"))),
  pick(O("ring", c="silver")), place(HELD, in_(DEST)),
  scene=S(o("ring_1", 0.4, 0.1, "gold", size=RING), o("ring_2", 0.4, -0.1, "silver", size=RING),
          o("pouch_1", 0.65, 0.0, size=(0.1, 0.08, 0.03), receptacle=True)),
  out=["ring_1", "pouch_1", "ring_2", "pouch_1"], note="'... too' = in {ref: destination}")

sec(H, "ellipsis", "florist")
I("stick the tulip in the bucket, same with the daffodil", put(O("tulip"), in_(O("bucket"))),
  pick(O("daffodil")), place(HELD, in_(DEST)),
  scene=S(o("tulip_1", 0.35, 0.2, "red", size=STEM), o("daffodil_1", 0.35, 0.05, "yellow", size=STEM),
          o("bucket_1", 0.7, -0.25, size=BUCKET)),
  out=["tulip_1", "bucket_1", "daffodil_1", "bucket_1"],
  note="'same with X' = 'X too' (convention of this split): the previous relation to the same destination")

sec(H, "ellipsis", "bakery")
I("put the bagel on the tray, and the croissant next to it", put(O("bagel"), on(O("tray"))),
  pick(O("croissant")), place(HELD, nxt(DEST)),
  scene=S(o("bagel_1", 0.35, 0.2, size=(0.1, 0.1, 0.04)), o("croissant_1", 0.35, -0.05, size=(0.13, 0.07, 0.05)),
          o("tray_1", 0.65, 0.0, size=(0.35, 0.45, 0.02))),
  out=["bagel_1", "tray_1", "croissant_1", "tray_1"],
  note="README: 'next to it' right after a place -> next_to {ref: destination}; the outcome of the second "
       "place is the destination anchor (the tray)")

sec(H, "ellipsis", "pet-shop")
I("put the catnip mouse in the cage then the bell as well", put(O("catnip mouse"), in_(O("cage"))),
  pick(O("bell")), place(HELD, in_(DEST)),
  scene=S(o("catnip-mouse_1", 0.35, 0.2, size=(0.07, 0.03, 0.03)), o("bell_1", 0.35, 0.0, size=(0.03, 0.03, 0.03)),
          o("cage_1", 0.65, -0.2, size=(0.4, 0.3, 0.25), receptacle=True)),
  out=["catnip-mouse_1", "cage_1", "bell_1", "cage_1"], note="'as well' = too")

# --------------------------------------------------------------- relations
sec(H, "relation", "jeweller")
I("the bead next to the clasp", pick(O("bead"), nxt(O("clasp"))),
  scene=S(o("clasp_1", 0.5, 0.1, size=(0.015, 0.01, 0.005)), o("bead_1", 0.5, 0.08, size=BEAD),
          o("bead_2", 0.5, -0.2, size=BEAD)), out=["bead_1"],
  note="bead_1 is 1 cm from the clasp, bead_2 30 cm away; next_to is frame-free")
I("the ring farthest from the lamp", pick(O("ring"), farthest(O("lamp"))),
  scene=S(o("lamp_1", 0.7, 0.4, size=(0.12, 0.12, 0.35)), o("ring_1", 0.5, 0.25, size=RING),
          o("ring_2", 0.45, -0.3, size=RING), o("ring_3", 0.5, 0.05, size=RING)), out=["ring_2"],
  note="distances to the lamp: ring_1 0.25, ring_3 0.40, ring_2 0.76")

sec(H, "relation", "electronics-repair")
I("grab the screw left of the circuit board", pick(O("screw"), left(O("circuit board"))),
  scene=S(o("circuit-board_1", 0.5, 0.0, size=(0.15, 0.1, 0.015)), o("screw_1", 0.5, 0.15, size=SCREW),
          o("screw_2", 0.5, -0.15, size=SCREW), cam=False), out=["screw_1"],
  note="robot frame only: left = +y")
I("the fuse between the relay and the capacitor", pick(O("fuse"), *between(O("relay"), O("capacitor"))),
  scene=S(o("relay_1", 0.5, 0.25, size=(0.03, 0.02, 0.02)), o("capacitor_1", 0.5, -0.05, size=(0.01, 0.01, 0.02)),
          o("fuse_1", 0.5, 0.1, size=(0.03, 0.006, 0.006)), o("fuse_2", 0.5, -0.3, size=(0.03, 0.006, 0.006))),
  out=["fuse_1"], note="fuse_1 lies on the line between the two, fuse_2 outside")

sec(H, "relation", "florist")
I("the vase behind the bucket", pick(O("vase"), behind(O("bucket"))),
  scene=S(o("bucket_1", 0.4, 0.0, size=BUCKET), o("vase_1", 0.7, 0.0, size=(0.12, 0.12, 0.3)),
          o("vase_2", 0.4, 0.35, size=(0.12, 0.12, 0.3)), cam=False), out=["vase_1"],
  note="robot frame only: behind = farther from the robot along x; vase_2 is beside it")

sec(H, "relation", "bakery")
I("take the bun in front of the big tin", pick(O("bun"), front(O("tin", s="large"))),
  scene=S(o("tin_1", 0.65, 0.0, size=(0.25, 0.14, 0.08), size_attr="large"),
          o("tin_2", 0.65, 0.35, size=(0.12, 0.1, 0.05), size_attr="small"),
          o("bread_1", 0.4, 0.0, size=(0.08, 0.08, 0.05)), o("bread_2", 0.4, 0.35, size=(0.08, 0.08, 0.05)), cam=False),
  out=["bread_1"], note="bun = bread (lexicon); robot frame only: in front = nearer the robot")

sec(H, "relation", "pet-shop")
I("the bowl closest to the cage", pick(O("bowl"), closest(O("cage"))),
  scene=S(o("cage_1", 0.65, 0.3, size=(0.35, 0.3, 0.25), receptacle=True),
          o("bowl_1", 0.38, 0.2, size=PBOWL), o("bowl_2", 0.4, -0.1, size=PBOWL), o("bowl_3", 0.6, -0.35, size=PBOWL)),
  out=["bowl_1"], note="centre distances to the cage: bowl_1 0.29, bowl_2 0.46, bowl_3 0.65")

sec(H, "relation", "blind-user")
I("the cup closest to the kettle please", pick(O("cup"), closest(O("kettle"))),
  scene=S(o("kettle_1", 0.55, 0.3, size=(0.18, 0.15, 0.22)), o("cup_1", 0.55, 0.1, size=(0.08, 0.08, 0.1)),
          o("cup_2", 0.5, -0.25, size=(0.08, 0.08, 0.1)), user=True), out=["cup_1"],
  note="bare phrase = pick; cup_1 is 0.2 m from the kettle, cup_2 0.56 m")

# --------------------------------------------------------------- regions
sec(H, "region", "electronics-repair")
I("take the screw from the left end of the bench", pick(O("screw"), on(T("left"))),
  scene=S(TABLE, o("screw_1", 0.55, 0.45, size=SCREW), o("screw_2", 0.55, -0.45, size=SCREW), cam=False),
  out=["screw_1"], note="a work surface by any name = table region; 'end' = side; robot frame only: left = +y")
I("put the iron stand at the back of the bench", put(O("iron stand"), on(T("back"))),
  note="region destination of the work surface")

sec(H, "region", "bakery")
I("the tray in the middle of the worktop", pick(O("tray"), on(T("center"))),
  scene=S(TABLE, o("tray_1", 0.55, 0.0, size=TRAY), o("tray_2", 0.3, 0.42, size=TRAY)),
  out=["tray_1"], note="worktop = the table for regions; center is frame-free; tray_2 sits near a corner")

sec(H, "region", "florist")
I("move that vase to the back of the counter", put(O("vase"), on(T("back"))),
  note="'that vase' = the vase; counter = the table for regions (README, session 5)")

sec(H, "region", "pet-shop")
I("put the water bowl in the front right corner of the table", put(O("water bowl"), on(T("front_right"))),
  note="corner region; 'in the corner' is a region, so relation on")

# --------------------------------------------------------------- parts
_CAB = [o("cabinet_1", 0.65, -0.2, size=(0.3, 0.3, 0.4), graspable=False),
        o("drawer_1", 0.65, -0.2, part="top drawer", part_of="cabinet_1", size=(0.26, 0.26, 0.1), z=0.33,
          graspable=False, receptacle=True),
        o("drawer_2", 0.65, -0.2, part="bottom drawer", part_of="cabinet_1", size=(0.26, 0.26, 0.1), z=0.08,
          graspable=False, receptacle=True)]
sec(H, "part", "electronics-repair")
I("drop the screws in the top drawer of the cabinet",
  pick(O("screw", n="all")), place(HELD, in_(O("drawer", part="top drawer", of=O("cabinet")))),
  scene=S(o("screw_1", 0.4, 0.2, size=SCREW), o("screw_2", 0.4, 0.05, size=SCREW), *_CAB),
  out=[["screw_1", "screw_2"], "drawer_1", ["screw_1", "screw_2"], "drawer_1"],
  note="part of a named parent; bare plural = all")

sec(H, "part", "jeweller")
I("put the brooch in the left compartment of the bead organiser",
  put(O("brooch"), in_(O("compartment", part="left compartment", of=O("bead organiser")))),
  scene=S(o("brooch_1", 0.4, 0.0, size=(0.04, 0.03, 0.01)),
          o("bead-organiser_1", 0.65, 0.0, size=(0.2, 0.3, 0.04), graspable=False),
          o("compartment_1", 0.65, 0.1, part="left compartment", part_of="bead-organiser_1", size=(0.18, 0.09, 0.03),
            z=0.02, graspable=False, receptacle=True),
          o("compartment_2", 0.65, -0.1, part="right compartment", part_of="bead-organiser_1", size=(0.18, 0.09, 0.03),
            z=0.02, graspable=False, receptacle=True)),
  out=["brooch_1", "compartment_1"], note="'organiser' kept as said (British spelling, no typo)")

sec(H, "part", "bakery")
I("slide the tray onto the middle shelf of the proving cabinet",
  put(O("tray"), on(O("shelf", part="middle shelf", of=O("proving cabinet")))),
  scene=S(o("tray_1", 0.35, 0.2, size=TRAY),
          o("proving-cabinet_1", 0.7, -0.2, size=(0.4, 0.4, 0.6), graspable=False),
          o("shelf_1", 0.7, -0.2, part="top shelf", part_of="proving-cabinet_1", size=(0.38, 0.38, 0.02), z=0.5,
            graspable=False, receptacle=True),
          o("shelf_2", 0.7, -0.2, part="middle shelf", part_of="proving-cabinet_1", size=(0.38, 0.38, 0.02), z=0.3,
            graspable=False, receptacle=True),
          o("shelf_3", 0.7, -0.2, part="bottom shelf", part_of="proving-cabinet_1", size=(0.38, 0.38, 0.02), z=0.1,
            graspable=False, receptacle=True)),
  out=["tray_1", "shelf_2"], note="'slide X onto Y' = put; the tray's footprint fits the shelf top")

sec(H, "part", "pet-shop")
I("the toy on the top level of the cage", pick(O("toy"), on(O("level", part="top level", of=O("cage")))),
  scene=S(o("cage_1", 0.6, 0.0, size=(0.4, 0.3, 0.4), graspable=False, receptacle=True),
          o("level_1", 0.6, 0.0, part="top level", part_of="cage_1", size=(0.38, 0.28, 0.01), z=0.25,
            graspable=False, receptacle=True),
          o("level_2", 0.6, 0.0, part="bottom level", part_of="cage_1", size=(0.38, 0.28, 0.01), z=0.005,
            graspable=False, receptacle=True),
          o("toy_1", 0.6, 0.08, size=TOY, z=0.285), o("toy_2", 0.6, -0.08, size=TOY, z=0.04)),
  out=["toy_1"], note="toy_1 rests on the top level (top 0.255), toy_2 on the bottom one")

sec(H, "part", "florist")
I("put the ribbon in the bottom drawer", put(O("ribbon"), in_(O("drawer", part="bottom drawer"))),
  scene=S(o("ribbon_1", 0.35, 0.2, size=(0.08, 0.08, 0.03)), *_CAB), out=["ribbon_1", "drawer_2"],
  note="a part named without its parent")

# --------------------------------------------------------------- pronouns
sec(H, "pronoun", "jeweller")
I("pick up the clasp and put it in the dish", put(O("clasp"), in_(O("dish"))),
  scene=S(o("clasp_1", 0.4, 0.1, size=(0.015, 0.01, 0.005)), o("dish_1", 0.6, -0.1, size=(0.1, 0.1, 0.02), receptacle=True)),
  out=["clasp_1", "dish_1"], note="'it' = the held clasp")

sec(H, "pronoun", "electronics-repair")
I("ok drop it in the bin now", place(HELD, in_(O("bin"))),
  scene=S(o("screw_1", 0.35, 0.0, size=SCREW, z=0.3), o("bin_1", 0.6, -0.2, size=(0.15, 0.12, 0.07)),
          o("tray_1", 0.6, 0.2, size=TRAY), held="screw_1"), out=["bin_1"],
  note="'it' = the held screw (scene held); one bin")

sec(H, "pronoun", "pet-shop")
I("grab the bone, then drop it in the red bowl", put(O("bone"), in_(O("bowl", c="red"))),
  scene=S(o("bone_1", 0.35, 0.0, size=(0.12, 0.04, 0.03)), o("bowl_1", 0.6, 0.2, "red", size=PBOWL),
          o("bowl_2", 0.6, -0.2, "blue", size=PBOWL)), out=["bone_1", "bowl_1"], note="'it' = held")

sec(H, "pronoun", "blind-user")
I("take the jar and hand it to me", pick(O("jar")),
  scene=S(o("jar_1", 0.45, 0.0, size=JAR), o("mug_1", 0.45, 0.3, size=(0.09, 0.09, 0.1)), user=True),
  out=["jar_1"], note="handing over is the pick itself (README): 'hand it to me' adds no primitive")

# --------------------------------------------------------------- verbs
sec(H, "verb", "florist")
I("tuck the fern into the vase", put(O("fern"), in_(O("vase"))),
  scene=S(o("fern_1", 0.35, 0.0, "green", size=STEM), o("vase_1", 0.7, -0.2, size=(0.12, 0.12, 0.3))),
  out=["fern_1", "vase_1"], note="'tuck X into Y' = put")

sec(H, "verb", "bakery")
I("transfer the buns onto the cooling rack", pick(O("bun", n="all")), place(HELD, on(O("cooling rack"))),
  scene=S(o("bread_1", 0.35, 0.15, size=(0.08, 0.08, 0.05)), o("bread_2", 0.35, 0.0, size=(0.08, 0.08, 0.05)),
          o("cooling-rack_1", 0.65, -0.15, size=(0.3, 0.4, 0.03), receptacle=True)),
  out=[["bread_1", "bread_2"], "cooling-rack_1", ["bread_1", "bread_2"], "cooling-rack_1"],
  note="transfer = put (README); buns = bread, bare plural = all")

sec(H, "verb", "pet-shop")
I("lift the catnip mouse out of the basket", pick(O("catnip mouse"), in_(O("basket"))),
  scene=S(o("basket_1", 0.55, 0.15), o("catnip-mouse_1", 0.55, 0.15, size=(0.07, 0.03, 0.03), z=0.03),
          o("catnip-mouse_2", 0.4, -0.25, size=(0.07, 0.03, 0.03))), out=["catnip-mouse_1"],
  note="'out of Y' with Y a container = in Y (README); the other mouse is on the counter")

sec(H, "verb", "electronics-repair")
I("set the relay down on the mat", put(O("relay"), on(O("mat"))),
  scene=S(o("relay_1", 0.35, 0.1, size=(0.03, 0.02, 0.02)), o("mat_1", 0.6, -0.15, size=(0.3, 0.3, 0.005), receptacle=True)),
  out=["relay_1", "mat_1"], note="'set X down on Y' = put")

sec(H, "verb", "jeweller")
I("fish the earring out of the dish", pick(O("earring"), in_(O("dish"))),
  scene=S(o("dish_1", 0.55, 0.1, size=(0.1, 0.1, 0.02), receptacle=True),
          o("earring_1", 0.55, 0.1, size=(0.015, 0.01, 0.01), z=0.012), o("earring_2", 0.45, -0.2, size=(0.015, 0.01, 0.01))),
  out=["earring_1"], note="'fish X out of Y' = pick X in Y")

# --------------------------------------------------------------- cue scope
sec(H, "cue-scope", "blind-user")
I("from my side, take the left jar and put it on the right tray",
  put(O("jar"), on(O("tray")), af=["leftmost"], daf=["rightmost"], cue="user"),
  scene=S(o("jar_1", 0.4, 0.2, size=JAR), o("jar_2", 0.4, -0.2, size=JAR),
          o("tray_1", 0.7, 0.25, size=TRAY), o("tray_2", 0.7, -0.25, size=TRAY), user=True),
  out=["jar_2", "tray_1"],
  note="a cue at the start holds for the whole sentence; user across: their left = -y (jar_2), right = +y (tray_1)")

sec(H, "cue-scope", "florist")
I("take the second stem from your left and put it in the vase nearest me",
  pick(O("stem"), af=[("leftmost", 2)], cue="robot"), place(HELD, in_(O("vase")), af=["frontmost"], cue="user"),
  scene=S(*row("stem", 3, x=0.35, y0=0.3, dy=-0.12, size=STEM),
          o("vase_1", 0.75, -0.3, size=(0.12, 0.12, 0.3)), o("vase_2", 0.55, -0.3, size=(0.12, 0.12, 0.3)), user=True),
  out=["stem_2", "vase_1"],
  note="each clause keeps its own cue: 'your left' (robot) for the pick, 'nearest me' (user: frontmost) for the "
       "place; the user stands at x = 1.3, so vase_1 (x 0.75) is nearer them")

sec(H, "cue-scope", "bakery")
I("from the camera's view, the tin on the right goes on the left tray",
  put(O("tin"), on(O("tray")), af=["rightmost"], daf=["leftmost"], cue="camera"),
  scene=S(o("tin_1", 0.35, 0.2, size=(0.13, 0.24, 0.08)), o("tin_2", 0.35, -0.2, size=(0.13, 0.24, 0.08)),
          o("tray_1", 0.7, 0.25, size=TRAY), o("tray_2", 0.7, -0.25, size=TRAY)),
  out=["tin_1", "tray_2"],
  note="the camera across: its right = +y (tin_1), its left = -y (tray_2); the tin (0.13 x 0.24) covers the "
       "tray's 0.3 x 0.22 top well over 30 %")

sec(H, "cue-scope", "pet-shop")
I("put the bowl on your left on the tray", put(O("bowl"), on(O("tray")), af=["leftmost"], cue="robot"),
  scene=S(o("bowl_1", 0.4, 0.2, size=PBOWL), o("bowl_2", 0.4, -0.1, size=PBOWL), o("tray_1", 0.7, -0.1, size=TRAY)),
  out=["bowl_1", "tray_1"], note="README: a cue inside a put's phrase is on both of its primitives")

# --------------------------------------------------------------- frame conflicts
sec(H, "frame-conflict", "blind-user")
I("the jar on my left from your point of view", pick(O("jar"), af=["leftmost"], conflict=("user", "robot")),
  scene=S(o("jar_1", 0.45, 0.2, size=JAR), o("jar_2", 0.45, -0.2, size=JAR), user=True), out=["defer"],
  note="'my left' and 'your point of view' contradict: conflict, clarify")

sec(H, "frame-conflict", "florist")
I("the leftmost vase, from my side and from the camera", pick(O("vase"), af=["leftmost"], conflict=("user", "camera")),
  scene=S(o("vase_1", 0.5, 0.2, size=(0.12, 0.12, 0.3)), o("vase_2", 0.5, -0.2, size=(0.12, 0.12, 0.3)), user=True),
  out=["defer"], note="two different viewers named for one side word")

sec(H, "frame-conflict", "electronics-repair")
I("grab the rightmost capacitor, robot's right, my right", pick(O("capacitor"), af=["rightmost"], conflict=("robot", "user")),
  scene=S(o("capacitor_1", 0.5, 0.1, size=(0.01, 0.01, 0.02)), o("capacitor_2", 0.5, -0.1, size=(0.01, 0.01, 0.02)),
          user=True), out=["defer"], note="robot's right and the user's right are opposite sides here")

# --------------------------------------------------------------- longer, run-on requests (part B classes)
sec(H, "plural", "electronics-repair")
I("put the screws in the magnetic tray, all of them", pick(O("screw", n="all")), place(HELD, in_(O("magnetic tray"))),
  scene=S(o("screw_1", 0.4, 0.2, size=SCREW), o("screw_2", 0.4, 0.1, size=SCREW), o("screw_3", 0.4, 0.0, size=SCREW),
          o("magnetic-tray_1", 0.65, -0.2, size=(0.12, 0.12, 0.02), receptacle=True)),
  out=[["screw_1", "screw_2", "screw_3"], "magnetic-tray_1", ["screw_1", "screw_2", "screw_3"], "magnetic-tray_1",
       ["screw_1", "screw_2", "screw_3"], "magnetic-tray_1"],
  note="'all of them' restates the bare plural: count all; 'magnetic tray' is a compound name (no attribute key)")

sec(H, "part", "bakery")
I("put the rye on the top shelf and the sourdough on the bottom one",
  put(O("rye"), on(O("shelf", part="top shelf"))), put(O("sourdough"), on(O("shelf", part="bottom shelf"))),
  scene=S(o("rye_1", 0.3, 0.25, size=LOAF), o("sourdough_1", 0.3, 0.0, size=(0.18, 0.18, 0.1)),
          o("bakers-rack_1", 0.7, -0.15, size=(0.4, 0.45, 0.6), cat="baker's rack", graspable=False),
          o("shelf_1", 0.7, -0.15, part="top shelf", part_of="bakers-rack_1", size=(0.38, 0.43, 0.02), z=0.5,
            graspable=False, receptacle=True),
          o("shelf_2", 0.7, -0.15, part="bottom shelf", part_of="bakers-rack_1", size=(0.38, 0.43, 0.02), z=0.1,
            graspable=False, receptacle=True)),
  out=["rye_1", "shelf_1", "sourdough_1", "shelf_2"],
  note="'the rye' / 'the sourdough' name loaves by their kind (the detector's labels); 'the bottom one' = the "
       "bottom shelf (the noun of the previous part)")

sec(H, "pronoun", "blind-user")
I("the mug near the kettle, give it to me", pick(O("mug"), near(O("kettle"))),
  scene=S(o("kettle_1", 0.55, 0.3, size=(0.18, 0.15, 0.22)), o("mug_1", 0.55, 0.17, size=MUG_),
          o("mug_2", 0.45, -0.3, size=MUG_), user=True),
  out=["mug_1"], note="handing over is the pick itself; 'it' is the mug just named, no second primitive")

sec(H, "relation", "electronics-repair")
I("grab the resistor that's sitting on the board", pick(O("resistor"), on(O("board"))),
  scene=S(o("board_1", 0.5, 0.2, size=(0.15, 0.1, 0.015)), o("resistor_1", 0.5, 0.2, size=(0.02, 0.005, 0.005), z=0.0175),
          o("resistor_2", 0.45, -0.2, size=(0.02, 0.005, 0.005))),
  out=["resistor_1"], note="'sitting on' = on; resistor_2 lies on the bench")

sec(H, "relation", "pet-shop")
I("the water bowl by the cage", pick(O("water bowl"), near(O("cage"))),
  scene=S(o("cage_1", 0.65, 0.25, size=(0.35, 0.3, 0.25), receptacle=True),
          o("water-bowl_1", 0.65, 0.01, size=PBOWL), o("water-bowl_2", 0.35, -0.35, size=PBOWL)),
  out=["water-bowl_1"], note="'the X by the Y' = near the Y (README); water-bowl_1 stands 1.5 cm from the cage")
