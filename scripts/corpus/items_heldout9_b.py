"""heldout9, part B (author F14, ids 001-099 of each class, after part A's): voices
``dental-clinic`` (a dentist and a dental nurse at the chair-side tray: dental mirrors,
probes, cotton rolls, gauze, suction tips, impression trays, bib clips, rinse cups,
toothbrushes, floss, a kidney dish) and ``flower-market`` (a stall at a flower market:
tulips, roses, peonies, sunflowers, eucalyptus, vases, pails, twine, floral foam, wrapping
paper, secateurs). Same rules and conventions as part A (its docstring).
"""

from build import I, sec
from kit import *

from items_heldout9_a import H, SZ, ob, rec, inside, ontop, table

SZ.update({
    # dental-clinic
    "dental mirror": (0.16, 0.02, 0.02), "probe": (0.16, 0.015, 0.015), "cotton roll": (0.04, 0.012, 0.012),
    "gauze": (0.08, 0.08, 0.02), "suction tip": (0.12, 0.02, 0.02), "impression tray": (0.09, 0.07, 0.03),
    "instrument tray": (0.3, 0.2, 0.02), "bib clip": (0.05, 0.02, 0.02), "bib": (0.3, 0.3, 0.005),
    "rinse cup": (0.07, 0.07, 0.09), "toothbrush": (0.18, 0.02, 0.02), "floss": (0.05, 0.05, 0.02),
    "mouthwash": (0.07, 0.07, 0.2), "fluoride rinse": (0.07, 0.07, 0.18), "retainer case": (0.08, 0.07, 0.04),
    "tub": (0.2, 0.15, 0.1), "glove box": (0.24, 0.12, 0.08), "sink": (0.4, 0.35, 0.15), "cart": (0.4, 0.5, 0.4),
    "kidney dish": (0.25, 0.12, 0.04),
    # flower-market
    "peony": (0.3, 0.1, 0.1), "vase": (0.12, 0.12, 0.25), "bud vase": (0.06, 0.06, 0.15),
    "secateurs": (0.2, 0.06, 0.02), "twine roll": (0.08, 0.08, 0.1), "ribbon": (0.08, 0.08, 0.03),
    "tulip": (0.35, 0.05, 0.05), "rose": (0.4, 0.06, 0.06), "pail": (0.25, 0.25, 0.25),
    "eucalyptus": (0.4, 0.1, 0.05), "lavender": (0.3, 0.05, 0.04), "ranunculus": (0.3, 0.07, 0.07),
    "floral foam": (0.22, 0.1, 0.08), "tote": (0.4, 0.2, 0.3), "watering can": (0.3, 0.15, 0.2),
    "wrapping paper": (0.5, 0.08, 0.08), "gerbera": (0.4, 0.1, 0.1), "carnation": (0.4, 0.05, 0.05),
    "jug": (0.14, 0.14, 0.22), "sweet pea": (0.25, 0.03, 0.03), "sunflower": (0.5, 0.12, 0.12),
    "shelf": (0.5, 0.22, 0.03), "crate": (0.4, 0.3, 0.3), "bucket": (0.3, 0.3, 0.3), "can": (0.066, 0.066, 0.12),
})

# ============================================================================ dental-clinic

sec(H, "plain", "dental-clinic")
I("Hand me the dental mirror.",
  pick(O("dental mirror")),
  scene=S(ob("dental-mirror_1", 0.45, 0.2), ob("probe_1", 0.45, 0.0), ob("probe_2", 0.45, -0.2)),
  out=["dental-mirror_1"],
  note="one dental mirror beside two probes")
I("Put the bib clip on the instrument tray, thanks.",
  put(O("bib clip"), on(O("instrument tray"))),
  scene=S(ob("bib-clip_1", 0.35, 0.2), rec("instrument-tray_1", 0.65, 0.2), ob("impression-tray_1", 0.55, -0.2)),
  out=["bib-clip_1", "instrument-tray_1"],
  note="the instrument tray by its whole name; an impression tray is another kind of tray")
I("Could you pass me the floss?",
  pick(O("floss")),
  scene=S(ob("floss_1", 0.45, 0.15), ob("mouthwash_1", 0.45, -0.15)),
  out=["floss_1"],
  note="one floss; the mouthwash is no floss")
I("Pop the gauze in the bin.",
  put(O("gauze"), in_(O("bin"))),
  scene=S(ob("gauze_1", 0.35, 0.2), ob("cotton-roll_1", 0.35, -0.1), rec("bin_1", 0.65, -0.1, size=(0.25, 0.25, 0.3))),
  out=["gauze_1", "bin_1"],
  note="one gauze pad, one bin")
I("grab the green rinse cup",
  pick(O("rinse cup", "green")),
  scene=S(ob("rinse-cup_1", 0.45, 0.2, "green"), ob("rinse-cup_2", 0.45, -0.15, "white")),
  out=["rinse-cup_1"],
  note="two rinse cups, green and white")

sec(H, "ordinal", "dental-clinic")
I("Second probe from the left, please.",
  pick(O("probe"), af=[("leftmost", 2)]),
  scene=S(*[ob(f"probe_{i + 1}", 0.5, round(0.2 - 0.15 * i, 3)) for i in range(4)], cam=False),
  out=["probe_2"],
  note="four probes in a row, robot frame only: the second from the robot's left is probe_2")

sec(H, "superlative", "dental-clinic")
I("Give me the smallest impression tray.",
  pick(O("impression tray"), af=["smallest"]),
  scene=S(ob("impression-tray_1", 0.45, 0.25, size=(0.1, 0.08, 0.035)),
          ob("impression-tray_2", 0.45, 0.05, size=(0.07, 0.055, 0.025)),
          ob("impression-tray_3", 0.45, -0.15, size=(0.085, 0.07, 0.03))),
  out=["impression-tray_2"],
  note="three impression trays of clearly different sizes: impression-tray_2 is the smallest")

sec(H, "middle", "dental-clinic")
I("Take the cotton roll in the middle.",
  pick(O("cotton roll"), af=["middle"]),
  scene=S(*col("cotton roll", 3, y=0.0, x0=0.35, dx=0.12, size=SZ["cotton roll"])),
  out=["cotton-roll_2"],
  note="three cotton rolls in a column: the middle one is the same in every frame")

sec(H, "negation", "dental-clinic")
I("Not the white toothbrush, the blue one.",
  pick(O("toothbrush", "blue", ex=[O("toothbrush", "white")])),
  scene=S(ob("toothbrush_1", 0.45, 0.2, "white"), ob("toothbrush_2", 0.45, 0.0, "blue"),
          ob("toothbrush_3", 0.45, -0.2, "green")),
  out=["toothbrush_2"],
  note="three toothbrushes: the blue one, not the white one")

sec(H, "exclusion", "dental-clinic")
I("Pass me the suction tip that's not yellow.",
  pick(O("suction tip", ex=[X("yellow")])),
  scene=S(ob("suction-tip_1", 0.45, 0.2, "yellow"), ob("suction-tip_2", 0.45, -0.15, "white")),
  out=["suction-tip_2"],
  note="two suction tips: the one that is not yellow is the white one")

sec(H, "other", "dental-clinic")
I("Put the pink retainer case in the tub and the other one on the tray.",
  put(O("retainer case", "pink"), in_(O("tub"))), put(O("retainer case", other=True), on(O("tray"))),
  scene=S(ob("retainer-case_1", 0.35, 0.2, "pink"), ob("retainer-case_2", 0.35, -0.05, "blue"),
          rec("tub_1", 0.65, 0.2), rec("tray_1", 0.65, -0.2)),
  out=["retainer-case_1", "tub_1", "retainer-case_2", "tray_1"],
  note="two retainer cases: the pink one into the tub, then the other (blue) one onto the tray")

sec(H, "correction", "dental-clinic")
I("Grab the mouthwash, I mean the fluoride rinse.",
  pick(O("fluoride rinse")),
  scene=S(ob("mouthwash_1", 0.45, 0.2), ob("fluoride-rinse_1", 0.45, -0.15)),
  out=["fluoride-rinse_1"],
  note="'I mean' retracts the mouthwash: the fluoride rinse")

sec(H, "coordination", "dental-clinic")
I("Drop the probe and the dental mirror on the instrument tray.",
  put(O("probe"), on(O("instrument tray"))), put(O("dental mirror"), on(O("instrument tray"))),
  scene=S(ob("probe_1", 0.35, 0.25), ob("dental-mirror_1", 0.35, 0.05), rec("instrument-tray_1", 0.65, 0.1),
          ob("impression-tray_1", 0.45, -0.25)),
  out=["probe_1", "instrument-tray_1", "dental-mirror_1", "instrument-tray_1"],
  note="both onto the instrument tray; the impression tray is another kind of tray")

sec(H, "relation", "dental-clinic")
I("Grab the toothbrush by the sink.",
  pick(O("toothbrush"), near(O("sink"))),
  scene=S(ob("sink_1", 0.6, 0.2), ob("toothbrush_1", 0.6, -0.0), ob("toothbrush_2", 0.4, -0.35)),
  out=["toothbrush_1"],
  note="toothbrush_1 lies 1.5 cm from the sink's edge, toothbrush_2 35 cm away")
I("the floss behind the mouthwash",
  pick(O("floss"), behind(O("mouthwash"))),
  scene=S(ob("mouthwash_1", 0.45, 0.1), ob("floss_1", 0.62, 0.1), ob("floss_2", 0.45, -0.2), cam=False),
  out=["floss_1"],
  note="robot frame only: behind the mouthwash (farther from the robot) is floss_1; floss_2 is beside it")

sec(H, "region", "dental-clinic")
I("Put the bib on the right side of the counter.",
  put(O("bib"), on(T("right"))),
  scene=S(table(), ob("bib_1", 0.35, 0.3), ob("bib-clip_1", 0.6, 0.3), cam=False),
  out=["bib_1", "table_1"],
  note="the counter is the work surface: its right half in the robot frame (no camera)")

sec(H, "part", "dental-clinic")
_cart = ob("cart_1", 0.65, 0.0, graspable=False)
_dl = ob("drawer_left", 0.47, 0.12, cat="drawer", z=0.3, size=(0.06, 0.2, 0.08), part_of="cart_1",
         part="left drawer", graspable=False, receptacle=True)
_dr = ob("drawer_right", 0.47, -0.12, cat="drawer", z=0.3, size=(0.06, 0.2, 0.08), part_of="cart_1",
         part="right drawer", graspable=False, receptacle=True)
I("Put the bib clip in the left drawer of the cart.",
  put(O("bib clip"), in_(O("drawer", part="left drawer", of=O("cart")))),
  scene=S(_cart, _dl, _dr, ob("bib-clip_1", 0.3, 0.3)),
  out=["bib-clip_1", "drawer_left"],
  note="the cart declares a left and a right drawer; 'left drawer' is the part's name")

sec(H, "unparsed", "dental-clinic")
I("Grab the probe with the blue handle.",
  pick(O("probe"), un=["blue handle"]),
  scene=S(ob("probe_1", 0.45, 0.2), ob("probe_2", 0.45, -0.15)),
  out=["defer"],
  note="a colour of a part (the handle) is reported with its noun: the pick defers")

I("Hand me the sterilised probe, the one still in its pouch.",
  pick(O("probe"), un=["sterilised", "still in its pouch"]),
  scene=S(ob("probe_1", 0.45, 0.2), ob("probe_2", 0.45, -0.15)),
  out=["defer"],
  note="'sterilised' has no attribute key and the pouch is no object of the scene: both reported, defer")

sec(H, "typo", "dental-clinic")
I("pass me the dental mirorr",
  pick(O("dental mirror")),
  scene=S(ob("dental-mirror_1", 0.45, 0.2), ob("probe_1", 0.45, -0.15)),
  out=["dental-mirror_1"],
  note="'mirorr' = mirror (a typo)")

sec(H, "frame-conflict", "dental-clinic")
I("Get the glove box that's on the left from my side and also from your side.",
  pick(O("glove box"), af=["leftmost"], conflict=("user", "robot")),
  scene=S(ob("glove-box_1", 0.45, 0.22), ob("glove-box_2", 0.45, -0.18)),
  out=["defer"],
  note="one side said for two viewers (me and the robot) whose lefts disagree: clarify the view")

sec(H, "cue-scope", "dental-clinic")
I("From the camera's view, put the toothbrush on the left into the cup on the right.",
  put(O("toothbrush"), in_(O("cup")), af=["leftmost"], daf=["rightmost"], cue="camera"),
  scene=S(ob("toothbrush_1", 0.4, 0.2), ob("toothbrush_2", 0.4, -0.2), rec("cup_1", 0.68, 0.25),
          rec("cup_2", 0.68, -0.25)),
  out=["toothbrush_2", "cup_1"],
  note="the camera cue holds for both steps: the camera's left is the robot's right (toothbrush_2), "
       "its right is the robot's left (cup_1)")

sec(H, "verb-unsupported", "dental-clinic")
I("Rinse the suction tip under the tap, would you.", err=True,
  note="rinsing is no pick or place: an error")

sec(H, "attribute", "dental-clinic")
I("Hand me the plastic mirror.",
  pick(O("mirror", m="plastic")),
  scene=S(ob("mirror_1", 0.45, 0.2, material="plastic", size=SZ["dental mirror"]),
          ob("mirror_2", 0.45, -0.15, material="metal", size=SZ["dental mirror"])),
  out=["mirror_1"],
  note="two mirrors, plastic and metal: the plastic one")

# ============================================================================ flower-market

sec(H, "plain", "flower-market")
I("Put the peony in the white vase.",
  put(O("peony"), in_(O("vase", "white"))),
  scene=S(ob("peony_1", 0.35, 0.2), rec("vase_1", 0.65, 0.2, "white", size=(0.14, 0.14, 0.25)),
          rec("vase_2", 0.65, -0.15, "blue", size=(0.14, 0.14, 0.25))),
  out=["peony_1", "vase_1"],
  note="one peony; two vases, the white one is the destination")
I("Could you grab the secateurs, love?",
  pick(O("secateurs")),
  scene=S(ob("secateurs_1", 0.45, 0.2), ob("scissors_1", 0.45, -0.15)),
  out=["secateurs_1"],
  note="'secateurs' is one object (no count); scissors are another tool")
I("Pass me the roll of twine.",
  pick(O("twine roll")),
  scene=S(ob("twine-roll_1", 0.45, 0.2), ob("ribbon_1", 0.45, -0.15)),
  out=["twine-roll_1"],
  note="'the roll of twine' = twine roll (a vessel named by its contents)")
I("Pop the ribbon in the crate, cheers.",
  put(O("ribbon"), in_(O("crate"))),
  scene=S(ob("ribbon_1", 0.35, 0.25), ob("twine-roll_1", 0.35, 0.05), rec("crate_1", 0.7, -0.1)),
  out=["ribbon_1", "crate_1"],
  note="one ribbon, one crate")

sec(H, "plural", "flower-market")
I("All the tulips into the bucket, please.",
  put(O("tulip", n="all"), in_(O("bucket"))),
  scene=S(ob("tulip_1", 0.35, 0.3, "red"), ob("tulip_2", 0.35, 0.18, "yellow"), ob("tulip_3", 0.35, 0.06, "pink"),
          ob("rose_1", 0.35, -0.1), rec("bucket_1", 0.75, -0.2)),
  out=[["tulip_1", "tulip_2", "tulip_3"], "bucket_1"] * 3,
  note="all three tulips (whatever their colour) into the bucket; the rose stays")
I("Grab the three roses.",
  pick(O("rose", n=3)),
  scene=S(ob("rose_1", 0.45, 0.2), ob("rose_2", 0.45, 0.0), ob("tulip_1", 0.45, -0.2)),
  out=["defer"],
  note="three roses asked for, only two on the table: the count does not hold, defer")

sec(H, "ellipsis", "flower-market")
I("Put the eucalyptus in the green pail and the lavender too.",
  put(O("eucalyptus"), in_(O("pail", "green"))), put(O("lavender"), in_(DEST)),
  scene=S(ob("eucalyptus_1", 0.35, 0.25), ob("lavender_1", 0.35, 0.05), rec("pail_1", 0.7, 0.15, "green"),
          rec("pail_2", 0.7, -0.2, "gray")),
  out=["eucalyptus_1", "pail_1", "lavender_1", "pail_1"],
  note="'the lavender too' goes into the same green pail")

sec(H, "comparative", "flower-market")
I("Put the taller of the two vases on the shelf.",
  put(O("vase"), on(O("shelf")), af=["tallest"]),
  scene=S(ob("vase_1", 0.35, 0.2, size=(0.12, 0.12, 0.18)), ob("vase_2", 0.35, -0.05, size=(0.12, 0.12, 0.3)),
          rec("shelf_1", 0.68, -0.1)),
  out=["vase_2", "shelf_1"],
  note="vase_2 (30 cm) is clearly taller than vase_1 (18 cm)")

sec(H, "pronoun", "flower-market")
I("Grab the ranunculus and put it in the bucket.",
  put(O("ranunculus"), in_(O("bucket"))),
  scene=S(ob("ranunculus_1", 0.35, 0.2), ob("rose_1", 0.35, -0.1), rec("bucket_1", 0.75, 0.0)),
  out=["ranunculus_1", "bucket_1"],
  note="'it' is the ranunculus")

sec(H, "verb", "flower-market")
I("Stash the floral foam in the tote.",
  put(O("floral foam"), in_(O("tote"))),
  scene=S(ob("floral-foam_1", 0.35, 0.2), ob("ribbon_1", 0.35, -0.1), rec("tote_1", 0.7, 0.0)),
  out=["floral-foam_1", "tote_1"],
  note="'stash X in Y' = put; the foam's 10 cm side fits the tote's 20 cm")
I("Set the wrapping paper down on the crate.",
  put(O("wrapping paper"), on(O("crate"))),
  scene=S(ob("wrapping-paper_1", 0.25, 0.25), ob("twine-roll_1", 0.35, -0.25), rec("crate_1", 0.7, 0.0)),
  out=["wrapping-paper_1", "crate_1"],
  note="'set X down on Y' = put on; the crate's top holds the roll")

sec(H, "verb-unsupported", "flower-market")
I("Trim the stems on the roses.", err=True,
  note="trimming is no pick or place: an error")

sec(H, "politeness", "flower-market")
I("Be an angel and hand me the orange gerbera.",
  pick(O("gerbera", "orange")),
  scene=S(ob("gerbera_1", 0.45, 0.2, "orange"), ob("gerbera_2", 0.45, -0.1, "pink")),
  out=["gerbera_1"],
  note="a request frame around a pick: the orange gerbera")
I("If it's not too much trouble, could the pink carnations go in the jug? Thank you so much.",
  put(O("carnation", "pink", n="all"), in_(O("jug"))),
  scene=S(ob("carnation_1", 0.35, 0.3, "pink"), ob("carnation_2", 0.35, 0.18, "pink"),
          ob("carnation_3", 0.35, 0.06, "white"), rec("jug_1", 0.7, -0.15)),
  out=[["carnation_1", "carnation_2"], "jug_1"] * 2,
  note="a bare plural with a colour: both pink carnations go in the jug, the white one stays")

sec(H, "multiword", "flower-market")
I("Fetch me the watering can.",
  pick(O("watering can")),
  scene=S(ob("watering-can_1", 0.45, 0.2), ob("can_1", 0.45, -0.15)),
  out=["watering-can_1"],
  note="a watering can is not a can: the one watering can")
I("Put the sweet pea in the bud vase.",
  put(O("sweet pea"), in_(O("bud vase"))),
  scene=S(ob("sweet-pea_1", 0.35, 0.2), rec("bud-vase_1", 0.68, 0.2), rec("vase_1", 0.68, -0.2)),
  out=["sweet-pea_1", "bud-vase_1"],
  note="the bud vase by its whole name; the plain vase is only a less specific label")

sec(H, "unparsed", "flower-market")
I("Grab the rose that's starting to droop.",
  pick(O("rose"), un=["starting to droop"]),
  scene=S(ob("rose_1", 0.45, 0.2), ob("rose_2", 0.45, -0.15)),
  out=["defer"],
  note="a condition with no attribute key is reported: the pick defers")
I("hand me the peony with the price tag on it",
  pick(O("peony"), un=["price tag on it"]),
  scene=S(ob("peony_1", 0.45, 0.2), ob("peony_2", 0.45, -0.15)),
  out=["defer"],
  note="what is attached to the stem is a part the scene does not declare: reported, defer")

sec(H, "typo", "flower-market")
I("put the tulip in the buckt",
  put(O("tulip"), in_(O("bucket"))),
  scene=S(ob("tulip_1", 0.35, 0.2), ob("rose_1", 0.35, -0.1), rec("bucket_1", 0.75, 0.0)),
  out=["tulip_1", "bucket_1"],
  note="'buckt' = bucket (a typo)")

sec(H, "attribute", "flower-market")
I("Right, grab the purple tulip.",
  pick(O("tulip", "purple")),
  scene=S(ob("tulip_1", 0.45, 0.2, "purple"), ob("tulip_2", 0.45, -0.05, "red"), ob("tulip_3", 0.45, -0.3, "red")),
  out=["tulip_1"],
  note="one purple tulip among three")

sec(H, "superlative", "flower-market")
I("Give me the smallest sunflower.",
  pick(O("sunflower"), af=["smallest"]),
  scene=S(ob("sunflower_1", 0.5, 0.3, size=(0.5, 0.12, 0.12)), ob("sunflower_2", 0.5, 0.1, size=(0.42, 0.1, 0.1)),
          ob("sunflower_3", 0.5, -0.12, size=(0.3, 0.07, 0.07))),
  out=["sunflower_3"],
  note="three sunflowers of clearly different sizes: sunflower_3 is the smallest")

sec(H, "exclusion", "flower-market")
I("Put every rose except the white one in the bucket.",
  put(O("rose", n="all", ex=[X("white")]), in_(O("bucket"))),
  scene=S(ob("rose_1", 0.35, 0.3, "red"), ob("rose_2", 0.35, 0.16, "red"), ob("rose_3", 0.35, 0.02, "white"),
          rec("bucket_1", 0.7, -0.2)),
  out=[["rose_1", "rose_2"], "bucket_1"] * 2,
  note="every rose but the white one: the two red roses, one pair each")

sec(H, "other", "flower-market")
I("Put the blue vase on the shelf and the other vase on the crate.",
  put(O("vase", "blue"), on(O("shelf"))), put(O("vase", other=True), on(O("crate"))),
  scene=S(ob("vase_1", 0.35, 0.2, "blue"), ob("vase_2", 0.35, -0.05, "white"), rec("shelf_1", 0.7, 0.2),
          rec("crate_1", 0.7, -0.2)),
  out=["vase_1", "shelf_1", "vase_2", "crate_1"],
  note="two vases: the blue one to the shelf, then the other (white) one onto the crate")
