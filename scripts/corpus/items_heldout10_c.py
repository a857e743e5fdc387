"""heldout10, part C (author F16, ids 001-099 of each class, after parts A and B): voices
``tea-shop`` (a loose-leaf tea shop: tea tins, teapots, teacups on saucers, strainers, a
kettle, an oolong jar, a matcha whisk) and ``post-office`` (a post-office counter: parcels,
envelopes, padded envelopes, postcards, a stamp book, a stamp roll, a postbag, a sack, a
parcel scale, a trolley with shelves). Conventions: ``items_heldout10_a.py``'s docstring.
"""

from build import I, sec
from kit import *
from items_heldout10_a import H, SZ, ob, sc, table

SZ.update({
    "teapot": (0.15, 0.15, 0.14), "tea tin": (0.08, 0.08, 0.12), "teacup": (0.09, 0.09, 0.06),
    "saucer": (0.14, 0.14, 0.015), "strainer": (0.08, 0.08, 0.03), "kettle": (0.18, 0.15, 0.22),
    "honey pot": (0.08, 0.08, 0.09), "sugar bowl": (0.1, 0.1, 0.07), "oolong jar": (0.09, 0.09, 0.13),
    "matcha whisk": (0.06, 0.06, 0.11), "sink": (0.4, 0.35, 0.15), "parcel": (0.2, 0.15, 0.1),
    "envelope": (0.22, 0.11, 0.005), "padded envelope": (0.25, 0.17, 0.01), "letter": (0.22, 0.11, 0.003),
    "postcard": (0.15, 0.1, 0.002), "stamp book": (0.1, 0.06, 0.005), "stamp roll": (0.05, 0.05, 0.03),
    "tape": (0.1, 0.1, 0.05), "postbag": (0.35, 0.25, 0.3), "sack": (0.4, 0.3, 0.3), "shelf": (0.45, 0.35, 0.02),
    "scale": (0.25, 0.25, 0.06), "mug": (0.09, 0.09, 0.1),
})

# ============================================================ tea-shop
SRC = "tea-shop"

sec(H, "plain", SRC)
I("can you grab the kettle for me",
  pick(O("kettle")),
  scene=sc(ob("kettle_1", 0.5, 0.15), ob("tea-tin_1", 0.45, -0.2)),
  out=["kettle_1"], note="the only kettle (no teapot look-alike in view)")
I("put the teacup on the saucer",
  put(O("teacup"), on(O("saucer"))),
  scene=sc(ob("teacup_1", 0.35, 0.2), ob("saucer_1", 0.6, -0.15, rec=True), ob("spoon_1", 0.4, -0.3)),
  out=["teacup_1", "saucer_1"], note="one teacup onto the saucer (top covers the cup's footprint)")
I("could I get the oolong jar please",
  pick(O("oolong jar")),
  scene=sc(ob("oolong-jar_1", 0.45, 0.2), ob("jar_1", 0.5, -0.15), ob("tea-tin_1", 0.65, 0.05)),
  out=["oolong-jar_1"], note="the oolong jar, not the plain jar")
I("strainer in the sink please",
  put(O("strainer"), in_(O("sink"))),
  scene=sc(ob("strainer_1", 0.35, 0.25), ob("sink_1", 0.6, -0.15, rec=True)),
  out=["strainer_1", "sink_1"], note="terse verbless put")
I("hand me the matcha whisk",
  pick(O("matcha whisk")),
  scene=sc(ob("matcha-whisk_1", 0.45, 0.2), ob("scoop_1", 0.55, -0.15, size=(0.12, 0.04, 0.03))),
  out=["matcha-whisk_1"], note="the only matcha whisk")
I("set the teapot on the tray",
  put(O("teapot"), on(O("tray"))),
  scene=sc(ob("teapot_1", 0.35, 0.2), ob("tray_1", 0.65, -0.1, rec=True)),
  out=["teapot_1", "tray_1"], note="teapot 0.15 x 0.15 on the 0.3 x 0.22 tray")

sec(H, "ordinal", SRC)
I("the fourth tea tin from the left",
  pick(O("tea tin"), af=[("leftmost", 4)]),
  scene=sc(*row("tea tin", 5, x=0.5, y0=0.36, dy=-0.18)),
  out=["tea-tin_4"], note="robot frame only: tins from +y; the fourth is tea-tin_4")

sec(H, "superlative", SRC)
I("the largest of the teapots, for the lady at the door",
  pick(O("teapot"), af=["largest"], un=["lady at the door"]),
  scene=sc(ob("teapot_1", 0.4, 0.25, size=(0.12, 0.12, 0.11)), ob("teapot_2", 0.4, -0.1, size=(0.2, 0.2, 0.18))),
  out=["defer"], note="who it is for is a purpose aside: reported from its first content word, defers")

sec(H, "middle", SRC)
I("the cup in the middle of the tray",
  pick(O("cup"), on(O("tray")), af=["middle"]),
  scene=sc(ob("tray_1", 0.5, 0.0, rec=True, size=(0.22, 0.45, 0.03)), ob("cup_1", 0.5, 0.15, z=0.08),
           ob("cup_2", 0.5, 0.0, z=0.08), ob("cup_3", 0.5, -0.15, z=0.08), ob("cup_4", 0.3, 0.35)),
  out=["cup_2"], note="the middle of the three cups on the tray (a qualified rank, README heldout8); cup_4 is off it")

sec(H, "negation", SRC)
I("the teacup that isn't on a saucer",
  pick(O("teacup"), on(O("saucer"), neg=True)),
  scene=sc(ob("saucer_1", 0.5, 0.2, rec=True), ob("teacup_1", 0.5, 0.2, z=0.045), ob("teacup_2", 0.45, -0.2)),
  out=["teacup_2"], note="teacup_1 sits on the saucer")

sec(H, "exclusion", SRC)
I("any mug apart from the white one",
  pick(O("mug", ex=[X("white")])),
  scene=sc(ob("mug_1", 0.4, 0.2, "white"), ob("mug_2", 0.55, -0.15, "teal")),
  out=["mug_2"], note="white excluded")

sec(H, "attribute", SRC)
I("the little green teapot",
  pick(O("teapot", "green", "small")),
  scene=sc(ob("teapot_1", 0.35, 0.25, "green", size_attr="small"), ob("teapot_2", 0.4, -0.1, "green", size_attr="large",
           size=(0.2, 0.2, 0.18)), ob("teapot_3", 0.65, 0.15, "blue", size_attr="small")),
  out=["teapot_1"], note="little = small; green and small: teapot_1")

sec(H, "coordination", SRC)
I("the teacup and the saucer onto the tray",
  put(O("teacup"), on(O("tray"))), put(O("saucer"), on(O("tray"))),
  scene=sc(ob("teacup_1", 0.35, 0.25), ob("saucer_1", 0.35, -0.05, rec=True), ob("tray_1", 0.65, 0.05, rec=True)),
  out=["teacup_1", "tray_1", "saucer_1", "tray_1"], note="terse coordinated put, the tray restated for each")

sec(H, "plural", SRC)
I("put both saucers on the tray",
  put(O("saucer", n=2), on(O("tray"))),
  scene=sc(ob("saucer_1", 0.35, 0.25, rec=True), ob("saucer_2", 0.35, -0.05, rec=True), ob("tray_1", 0.7, 0.1, rec=True)),
  out=[["saucer_1", "saucer_2"], "tray_1"] * 2, note="exactly two saucers")

sec(H, "pronoun", SRC)
I("take the strainer off the teapot and put it in the sink",
  put(O("strainer"), in_(O("sink")), on(O("teapot"))),
  scene=sc(ob("teapot_1", 0.4, 0.2), ob("strainer_1", 0.4, 0.2, z=0.155), ob("strainer_2", 0.35, -0.2),
           ob("sink_1", 0.7, -0.1, rec=True)),
  out=["strainer_1", "sink_1"], note="the strainer resting on the teapot; 'it' = that strainer")

sec(H, "verb", SRC)
I("plonk the honey pot on the tray",
  put(O("honey pot"), on(O("tray"))),
  scene=sc(ob("honey-pot_1", 0.35, 0.2), ob("tray_1", 0.65, -0.1, rec=True)),
  out=["honey-pot_1", "tray_1"], note="'plonk' = put")

sec(H, "verb-unsupported", SRC)
I("pour me a cup of the sencha",
  err=True,
  scene=sc(ob("teapot_1", 0.5, 0.0)), out=["defer"], note="pouring is unsupported: an error")

sec(H, "politeness", SRC)
I("if it's no trouble, could you fetch me the honey pot, thanks a million",
  pick(O("honey pot")),
  scene=sc(ob("honey-pot_1", 0.45, 0.2), ob("sugar-bowl_1", 0.55, -0.15)),
  out=["honey-pot_1"], note="request frame and closer consumed")

sec(H, "typo", SRC)
I("grab the tea tin beside the kettel",
  pick(O("tea tin"), nxt(O("kettle"))),
  scene=sc(ob("kettle_1", 0.5, 0.15), ob("tea-tin_1", 0.5, 0.3), ob("tea-tin_2", 0.5, -0.25)),
  out=["tea-tin_1"], note="'kettel' = kettle; tea-tin_1 beside it")

sec(H, "unparsed", SRC)
I("the teapot with the bamboo handle",
  pick(O("teapot"), un=["bamboo handle"]),
  scene=sc(ob("teapot_1", 0.4, 0.2), ob("teapot_2", 0.55, -0.15)),
  out=["defer"], note="a part's material the schema cannot carry: reported, defers")

sec(H, "correction", SRC)
I("the jasmine jar, sorry, the oolong jar",
  pick(O("oolong jar")),
  scene=sc(ob("jasmine-jar_1", 0.45, 0.2), ob("oolong-jar_1", 0.55, -0.15)),
  out=["oolong-jar_1"], note="jasmine jar retracted")

sec(H, "relation", SRC)
I("the cup behind the teapot",
  pick(O("cup"), behind(O("teapot"))),
  scene=sc(ob("teapot_1", 0.4, 0.0), ob("cup_1", 0.65, 0.0), ob("cup_2", 0.4, 0.3)),
  out=["cup_1"], note="behind = farther from the robot: cup_1")

sec(H, "region", SRC)
I("put the kettle in the middle of the counter",
  put(O("kettle"), on(T("center"))),
  scene=sc(table(), ob("kettle_1", 0.3, 0.3), ob("teapot_1", 0.3, -0.2)),
  out=["kettle_1", "table_1"], note="the counter is the work surface: its center region")

sec(H, "multiword", SRC)
I("the tea tin next to the sugar bowl",
  pick(O("tea tin"), nxt(O("sugar bowl"))),
  scene=sc(ob("sugar-bowl_1", 0.45, 0.15), ob("tea-tin_1", 0.45, 0.29), ob("tea-tin_2", 0.5, -0.25),
           ob("bowl_1", 0.5, -0.1)),
  out=["tea-tin_1"], note="beside the sugar bowl (the plain bowl is by the other tin)")

sec(H, "comparative", SRC)
I("the mug that's taller than the teapot",
  pick(O("mug"), A("taller_than", O("teapot"))),
  scene=sc(ob("mug_1", 0.4, 0.25, size=(0.09, 0.09, 0.08)), ob("mug_2", 0.4, -0.1, size=(0.09, 0.09, 0.18)),
           ob("teapot_1", 0.7, 0.05)),
  out=["mug_2"], note="only mug_2 (0.18) is taller than the teapot (0.14)")

sec(H, "cue-scope", SRC)
I("from the camera's view, the leftmost teacup",
  pick(O("teacup"), af=["leftmost"], cue="camera"),
  scene=sc(*row("teacup", 3, x=0.5, y0=0.25, dy=-0.25), cam=True),
  out=["teacup_3"], note="camera left = -y: teacup_3")

sec(H, "frame-conflict", SRC)
I("the right teapot, from both your side and mine",
  pick(O("teapot"), af=["rightmost"], conflict=["robot", "user"]),
  scene=sc(*row("teapot", 2, x=0.5, y0=0.2, dy=-0.4), user=True),
  out=["defer"], note="robot and user across the table name opposite sides: frame conflict")

sec(H, "ellipsis", SRC)
I("put the spoon on the saucer and the strainer there too",
  put(O("spoon"), on(O("saucer"))), put(O("strainer"), on(DEST)),
  scene=sc(ob("spoon_1", 0.35, 0.25), ob("strainer_1", 0.35, -0.05), ob("saucer_1", 0.65, 0.05, rec=True)),
  out=["spoon_1", "saucer_1", "strainer_1", "saucer_1"], note="'there too' = on the same saucer")

sec(H, "other", SRC)
I("the blue teacup on the tray and the other one on the saucer",
  put(O("teacup", "blue"), on(O("tray"))), put(O("teacup", other=True), on(O("saucer"))),
  scene=sc(ob("teacup_1", 0.35, 0.25, "blue"), ob("teacup_2", 0.35, -0.05, "white"), ob("tray_1", 0.7, 0.25, rec=True),
           ob("saucer_1", 0.7, -0.2, rec=True)),
  out=["teacup_1", "tray_1", "teacup_2", "saucer_1"], note="'the other one' = the other teacup")

# ============================================================ post-office
SRC = "post-office"

sec(H, "plain", SRC)
I("put this parcel on the scale",
  put(O("parcel"), on(O("scale"))),
  scene=sc(ob("parcel_1", 0.35, 0.2), ob("scale_1", 0.65, -0.15, rec=True)),
  out=["parcel_1", "scale_1"], note="the only parcel onto the scale")
I("pass me the tape, cheers",
  pick(O("tape")),
  scene=sc(ob("tape_1", 0.45, 0.15), ob("stamp-roll_1", 0.5, -0.2)),
  out=["tape_1"], note="the only tape")
I("drop the letter in the postbag",
  put(O("letter"), in_(O("postbag"))),
  scene=sc(ob("letter_1", 0.35, 0.25), ob("postbag_1", 0.65, -0.15, rec=True)),
  out=["letter_1", "postbag_1"], note="the letter (0.11) fits the postbag (0.25)")
I("can you grab the padded envelope",
  pick(O("padded envelope")),
  scene=sc(ob("padded-envelope_1", 0.45, 0.2), ob("envelope_1", 0.5, -0.2)),
  out=["padded-envelope_1"], note="the padded envelope, not the plain one")
I("the stamp book please",
  pick(O("stamp book")),
  scene=sc(ob("stamp-book_1", 0.45, 0.15), ob("stamp-roll_1", 0.5, -0.2)),
  out=["stamp-book_1"], note="a bare referring phrase is a pick")
I("move the small box onto the scale",
  put(O("box", s="small"), on(O("scale"))),
  scene=sc(ob("box_1", 0.35, 0.25, size_attr="small"), ob("box_2", 0.35, -0.1, size_attr="large", size=(0.3, 0.25, 0.25)),
           ob("scale_1", 0.7, 0.1, rec=True)),
  out=["box_1", "scale_1"], note="the small box (detector says small) onto the scale")

sec(H, "ordinal", SRC)
I("the second parcel from the front",
  pick(O("parcel"), af=[("frontmost", 2)]),
  scene=sc(*col("parcel", 3, y=0.0, x0=0.3, dx=0.2)),
  out=["parcel_2"], note="robot frame only: front = small x; the second is parcel_2")

sec(H, "superlative", SRC)
I("give me the heaviest parcel",
  pick(O("parcel"), un=["heaviest"]),
  scene=sc(ob("parcel_1", 0.4, 0.2), ob("parcel_2", 0.55, -0.15)),
  out=["defer"], note="weight has no slot: reported, defers")
I("the parcel closest to the scale",
  pick(O("parcel"), closest(O("scale"))),
  scene=sc(ob("scale_1", 0.5, 0.3, rec=True), ob("parcel_1", 0.5, 0.05), ob("parcel_2", 0.45, -0.35)),
  out=["parcel_1"], note="parcel_1 is much nearer the scale")

sec(H, "middle", SRC)
I("the middle one of the three envelopes",
  pick(O("envelope"), af=["middle"]),
  scene=sc(*row("envelope", 3, x=0.5, y0=0.25, dy=-0.25)),
  out=["envelope_2"], note="three envelopes in a row; 'of the three' restates the number (no count)")

sec(H, "negation", SRC)
I("the parcel that isn't in the sack",
  pick(O("parcel"), in_(O("sack"), neg=True)),
  scene=sc(ob("sack_1", 0.6, 0.15, rec=True), ob("parcel_1", 0.6, 0.15, z=0.1), ob("parcel_2", 0.35, -0.25)),
  out=["parcel_2"], note="parcel_1 is inside the sack")

sec(H, "exclusion", SRC)
I("any envelope but the brown ones",
  pick(O("envelope", ex=[X("brown")])),
  scene=sc(ob("envelope_1", 0.35, 0.25, "brown"), ob("envelope_2", 0.35, -0.05, "brown"),
           ob("envelope_3", 0.65, 0.1, "white")),
  out=["envelope_3"], note="both brown envelopes excluded")

sec(H, "attribute", SRC)
I("the white envelope, the big one",
  pick(O("envelope", "white", "large")),
  scene=sc(ob("envelope_1", 0.35, 0.25, "white", size_attr="large", size=(0.3, 0.2, 0.005)),
           ob("envelope_2", 0.35, -0.1, "white", size_attr="small", size=(0.16, 0.09, 0.005)),
           ob("envelope_3", 0.65, 0.1, "brown", size_attr="large", size=(0.3, 0.2, 0.005))),
  out=["envelope_1"], note="white and large: envelope_1")

sec(H, "coordination", SRC)
I("the letter and the postcard both go in the postbag",
  put(O("letter"), in_(O("postbag"))), put(O("postcard"), in_(O("postbag"))),
  scene=sc(ob("letter_1", 0.3, 0.25), ob("postcard_1", 0.3, -0.05), ob("postbag_1", 0.65, 0.05, rec=True)),
  out=["letter_1", "postbag_1", "postcard_1", "postbag_1"], note="'both' restates the two conjuncts (no count)")

sec(H, "plural", SRC)
I("all the letters in the sack",
  put(O("letter", n="all"), in_(O("sack"))),
  scene=sc(ob("letter_1", 0.3, 0.3), ob("letter_2", 0.3, 0.05), ob("letter_3", 0.3, -0.2), ob("sack_1", 0.7, 0.0, rec=True)),
  out=[["letter_1", "letter_2", "letter_3"], "sack_1"] * 3, note="terse plural put: every letter into the sack")

sec(H, "pronoun", SRC)
I("the parcel on the scale, lift it off and put it in the sack",
  put(O("parcel"), in_(O("sack")), on(O("scale"))),
  scene=sc(ob("scale_1", 0.4, 0.2, rec=True), ob("parcel_1", 0.4, 0.2, z=0.11), ob("parcel_2", 0.35, -0.2),
           ob("sack_1", 0.7, -0.1, rec=True)),
  out=["parcel_1", "sack_1"], note="'it' = the parcel on the scale; 'lift it off' is the pick")

sec(H, "verb", SRC)
I("shove the parcel in the sack",
  put(O("parcel"), in_(O("sack"))),
  scene=sc(ob("parcel_1", 0.35, 0.2), ob("sack_1", 0.65, -0.15, rec=True)),
  out=["parcel_1", "sack_1"], note="'shove X in Y' = put")

sec(H, "verb-unsupported", SRC)
I("seal that envelope for me",
  err=True,
  scene=sc(ob("envelope_1", 0.5, 0.0)), out=["defer"], note="sealing is unsupported: an error")
I("grab the parcel and weigh it",
  pick(O("parcel")), top=["weigh it"],
  scene=sc(ob("parcel_1", 0.45, 0.2), ob("envelope_1", 0.5, -0.2)),
  out=["parcel_1"], note="the unsupported trailing step is a top-level span; the pick does not depend on it")

sec(H, "politeness", SRC)
I("afternoon! would you be so good as to pass the stamp roll",
  pick(O("stamp roll")),
  scene=sc(ob("stamp-roll_1", 0.45, 0.2), ob("tape_1", 0.5, -0.15)),
  out=["stamp-roll_1"], note="greeting and request frame consumed")

sec(H, "typo", SRC)
I("the envolope on the left",
  pick(O("envelope"), af=["leftmost"]),
  scene=sc(*row("envelope", 2, x=0.5, y0=0.2, dy=-0.4)),
  out=["envelope_1"], note="'envolope' = envelope; robot left = +y")

sec(H, "unparsed", SRC)
I("the parcel marked fragile",
  pick(O("parcel"), un=["marked fragile"]),
  scene=sc(ob("parcel_1", 0.4, 0.2), ob("parcel_2", 0.55, -0.15)),
  out=["defer"], note="a label on the parcel has no slot: reported, defers")

sec(H, "correction", SRC)
I("the big box, no, the small one",
  pick(O("box", s="small")),
  scene=sc(ob("box_1", 0.35, 0.25, size_attr="large", size=(0.3, 0.25, 0.25)), ob("box_2", 0.4, -0.2, size_attr="small")),
  out=["box_2"], note="the big box retracted; the small one keeps the noun")

sec(H, "relation", SRC)
I("the envelope under the stamp book",
  pick(O("envelope"), under(O("stamp book"))),
  scene=sc(ob("envelope_1", 0.5, 0.2), ob("stamp-book_1", 0.5, 0.2, z=0.0075), ob("envelope_2", 0.5, -0.2)),
  out=["envelope_1"], note="the stamp book lies on envelope_1")

sec(H, "region", SRC)
I("put the parcel on the right side of the counter",
  put(O("parcel"), on(T("right"))),
  scene=sc(table(), ob("parcel_1", 0.3, 0.2), ob("envelope_1", 0.35, -0.1)),
  out=["parcel_1", "table_1"], note="the counter is the work surface: its right region (robot frame)")

sec(H, "part", SRC)
I("the parcel on the bottom shelf of the trolley",
  pick(O("parcel"), on(O("shelf", part="bottom shelf", of=O("trolley")))),
  scene=sc(ob("trolley_1", 0.6, 0.0, size=(0.45, 0.35, 0.6)),
           ob("shelf_1", 0.6, 0.0, part_of="trolley_1", part="top shelf", z=0.4, rec=True),
           ob("shelf_2", 0.6, 0.0, part_of="trolley_1", part="bottom shelf", z=0.1, rec=True),
           ob("parcel_1", 0.6, 0.05, z=0.16), ob("parcel_2", 0.6, -0.05, z=0.46)),
  out=["parcel_1"], note="parcel_1 on the bottom shelf, parcel_2 on the top one")

sec(H, "multiword", SRC)
I("the padded envelope next to the stamp roll",
  pick(O("padded envelope"), nxt(O("stamp roll"))),
  scene=sc(ob("stamp-roll_1", 0.45, 0.1), ob("padded-envelope_1", 0.45, 0.25), ob("padded-envelope_2", 0.5, -0.3),
           ob("envelope_1", 0.55, -0.05)),
  out=["padded-envelope_1"], note="beside the stamp roll")

sec(H, "comparative", SRC)
I("the box that's smaller than the parcel",
  pick(O("box"), A("smaller_than", O("parcel"))),
  scene=sc(ob("box_1", 0.35, 0.25, size=(0.08, 0.06, 0.05)), ob("box_2", 0.35, -0.1, size=(0.3, 0.25, 0.25)),
           ob("parcel_1", 0.7, 0.1)),
  out=["box_1"], note="box_1 is smaller than the parcel, box_2 larger")

sec(H, "cue-scope", SRC)
I("from where you are, the front parcel, put it on the scale",
  put(O("parcel"), on(O("scale")), af=["frontmost"], cue="robot"),
  scene=sc(*col("parcel", 2, y=0.2, x0=0.3, dx=0.25), ob("scale_1", 0.5, -0.25, rec=True), cam=True),
  out=["parcel_1", "scale_1"], note="robot cue on both primitives: parcel_1 nearest the robot")

sec(H, "ellipsis", SRC)
I("the letter in the postbag, and the postcard as well",
  put(O("letter"), in_(O("postbag"))), put(O("postcard"), in_(DEST)),
  scene=sc(ob("letter_1", 0.3, 0.25), ob("postcard_1", 0.3, -0.05), ob("postbag_1", 0.65, 0.05, rec=True)),
  out=["letter_1", "postbag_1", "postcard_1", "postbag_1"], note="'as well' = into the same postbag")

sec(H, "other", SRC)
I("the brown parcel on the scale, then the other parcel in the sack",
  put(O("parcel", "brown"), on(O("scale"))), put(O("parcel", other=True), in_(O("sack"))),
  scene=sc(ob("parcel_1", 0.3, 0.25, "brown"), ob("parcel_2", 0.3, -0.1, "white"), ob("scale_1", 0.7, 0.25, rec=True),
           ob("sack_1", 0.7, -0.2, rec=True)),
  out=["parcel_1", "scale_1", "parcel_2", "sack_1"], note="the brown one onto the scale; the other into the sack")
