"""heldout8, part A (author F12, ids 001-099 of each class): the untouched second fresh split
of session 6. Parts A-C together cover every class of data/corpus/README.md plus
``correction``, about a fifth of them plain requests.

Voices new to the corpus, two per file: ``hospital-ward`` (a ward nurse at a bedside table or
a med cart: saline bags, IV bags, pill cups, specimen tubes, gauze, a BP cuff, a sharps bin)
and ``music-shop`` (staff and customers at a music-shop counter: guitar picks, capos, tuners,
drumsticks, harmonicas, rosin, a gig bag). Part B: ``pottery``, ``sushi-counter``; part C:
``toy-repair``, ``laundry``.

Written by hand from the program schema (``language/query.py``), data/corpus/README.md's
conventions and the call format of kit.py / build.py only: no parser, grounder or bench was
run on these items; no parser source, parser test, corpus jsonl or other items file's
sentences or scenes were read. Scene frames as in kit.py: robot left = +y, front = nearer the
robot (small x); the standard external camera stands across the table (its left = -y, its
front = large x). With no cue, a directional word is read in every frame the scene offers, so
a scene meant to execute one has no camera (``cam=False``); a scene with the camera whose
frames disagree defers. A human-view cue ("my left") with no posed user reads in the external
camera. Every object that receives a place is a receptacle (``receptacle=True`` where its
label is no listed container or support) and fits by docs/grounding.md's rule. A scene with a
table region holds ``table_1`` (top at z = 0). Any primitive with an unparsed span defers.

Conventions applied in parts A-C beyond data/corpus/README.md (each consistent with it):

- Abbreviations a trade says as names stay as said, lower case: "BP cuff" = category
  ``bp cuff``, "IV bag" = ``iv bag``, "obs trolley" = ``obs trolley``.
- Request frames and closers consumed like politeness: "be a darling and", "when you get a
  sec", "thanks ever so", "hate to be a pain, but", "if you would", "much appreciated"; the
  sushi chef's "hai" / "onegai" / "onegaishimasu" / "dozo" are politeness words (please /
  yes / here you are); "my bad" marks a self-correction like "sorry".
- Verbs: "stash X in Y", "pop X on Y", "park X on Y", "nestle X in Y", "tuck X into Y",
  "lay X on Y", "plonk X in Y", "bung X in Y" = put; "grab", "fetch", "get me" = pick.
- A terse "X and Y onto / into Z" with no verb is the put it names (README: terse command).
- Condition and process words with no attribute key are reported: "half empty", "leather
  hard", "bone dry", "bisqued", "still damp", "frayed", "ripped" (README: condition words).
- "that's the one" / "that one there" after a description is a pointing tag, consumed.
- "the one on the end" (no end named) = ``last`` (README: "second from the end").
- "the X in the middle of the Y" where Y is no work surface (a rack, a tray) = the middle X
  among those in / on Y: anchor-free ``middle`` with the ``in`` / ``on`` anchor (a qualified
  rank, docs/grounding.md); "the middle of the table / counter" stays a region.
"""

from build import I, sec
from kit import *

H = "heldout8"
#: Sizes of this part's categories not in kit.SIZES (w, d, h in metres).
SZ = {
    "saline bag": (0.12, 0.08, 0.03), "iv bag": (0.12, 0.08, 0.03), "pill cup": (0.04, 0.04, 0.04),
    "pulse oximeter": (0.06, 0.04, 0.04), "thermometer": (0.15, 0.03, 0.02), "gauze pack": (0.1, 0.08, 0.02),
    "sharps bin": (0.2, 0.15, 0.25), "sink": (0.4, 0.35, 0.15), "specimen tube": (0.02, 0.02, 0.1),
    "face mask": (0.17, 0.1, 0.01), "vial": (0.02, 0.02, 0.05), "cold box": (0.3, 0.2, 0.15),
    "bin": (0.25, 0.25, 0.3), "glove box": (0.24, 0.12, 0.08), "bp cuff": (0.2, 0.12, 0.05),
    "obs trolley": (0.45, 0.35, 0.06), "saline flush": (0.15, 0.02, 0.02), "syringe": (0.12, 0.02, 0.02),
    "gauze roll": (0.06, 0.06, 0.05), "drawer": (0.28, 0.3, 0.1), "blood tube": (0.02, 0.02, 0.1),
    "specimen pot": (0.06, 0.06, 0.07), "rack": (0.25, 0.15, 0.12), "kidney dish": (0.25, 0.12, 0.04),
    "pill organiser": (0.2, 0.08, 0.03), "wristband": (0.1, 0.03, 0.01), "med cart": (0.4, 0.45, 0.5),
    "water jug": (0.12, 0.12, 0.22), "cup": (0.08, 0.08, 0.1), "stethoscope": (0.2, 0.15, 0.03),
    "trolley": (0.4, 0.3, 0.1), "capo": (0.08, 0.05, 0.03), "guitar pick": (0.03, 0.03, 0.005),
    "tuner": (0.06, 0.05, 0.03), "clip-on tuner": (0.06, 0.05, 0.03), "pedal tuner": (0.1, 0.07, 0.05),
    "string pack": (0.12, 0.12, 0.01), "drumstick": (0.4, 0.02, 0.02), "rosin": (0.06, 0.06, 0.02),
    "harmonica": (0.1, 0.03, 0.02), "metronome": (0.1, 0.1, 0.2), "patch cable": (0.15, 0.1, 0.02),
    "strap": (0.2, 0.08, 0.02), "reed box": (0.1, 0.05, 0.02), "tin": (0.12, 0.12, 0.06),
    "jar": (0.09, 0.09, 0.12), "shelf": (0.4, 0.2, 0.03), "gig bag": (0.6, 0.25, 0.08),
    "bucket": (0.25, 0.25, 0.3), "valve oil": (0.04, 0.04, 0.1), "slide": (0.06, 0.02, 0.02),
    "pocket": (0.15, 0.18, 0.03), "string winder": (0.12, 0.03, 0.02), "speaker": (0.2, 0.2, 0.3),
    "amp": (0.3, 0.2, 0.22), "display case": (0.4, 0.3, 0.2), "ukulele": (0.55, 0.18, 0.06),
    "drum key": (0.05, 0.03, 0.01), "tray": (0.3, 0.22, 0.03), "drum stool": (0.35, 0.35, 0.45),
}


def b(oid: str, x: float, y: float, c: str | None = None, **kw) -> dict:
    """A scene object sized from SZ (else kit's sizes), standing on the table; its label is the
    SZ name the id spells (so "wind-up-robot_1" is a "wind-up robot"), else the id's words."""
    stem = oid.rsplit("_", 1)[0]
    cat = kw.pop("cat", None) or {k.replace(" ", "-"): k for k in SZ}.get(stem) or stem.replace("-", " ")
    if "size" not in kw and cat in SZ:
        kw["size"] = SZ[cat]
    return o(oid, x, y, c, cat=cat, **kw)


def table() -> dict:
    return o("table_1", 0.5, 0.0, cat="table", z=-0.01)


# ================================================================ hospital-ward

sec(H, "plain", "hospital-ward")
I("Pass me the pulse oximeter, please.", pick(O("pulse oximeter")),
  scene=S(b("pulse-oximeter_1", 0.45, 0.1), b("thermometer_1", 0.5, -0.15), b("thermometer_2", 0.6, 0.3)),
  out=["pulse-oximeter_1"], note="one pulse oximeter beside two thermometers")
I("can you hand me the thermometer", pick(O("thermometer")),
  scene=S(b("thermometer_1", 0.45, 0.2), b("thermometer_2", 0.55, -0.2), b("pill-cup_1", 0.4, 0.0)),
  out=["defer"], note="two identical thermometers and nothing in the request tells them apart")
I("Right, get me the gauze roll off the trolley.", pick(O("gauze roll"), on(O("trolley"))),
  scene=S(b("trolley_1", 0.55, 0.2), b("gauze-roll_1", 0.55, 0.2, z=0.125), b("gauze-roll_2", 0.45, -0.25),
          b("bp-cuff_1", 0.7, -0.1)),
  out=["gauze-roll_1"], note="one gauze roll rests on the trolley top (z 0.1), the other on the table")

sec(H, "ordinal", "hospital-ward")
I("Second saline bag from the left, please.", pick(O("saline bag"), af=[("leftmost", 2)]),
  scene=S(*row("saline bag", 3, y0=0.3, dy=-0.22, size=SZ["saline bag"]), cam=False),
  out=["saline-bag_2"], note="robot frame only (no camera): from the left (+y) saline-bag_1, then _2")
I("Grab the third pill cup from my right.", pick(O("pill cup"), af=[("rightmost", 3)], cue="user"),
  scene=S(*row("pill cup", 4, y0=0.3, dy=-0.2, size=SZ["pill cup"])),
  out=["pill-cup_3"], note="my right with no posed user = the camera's right = robot +y: pill-cup_1, _2, then _3")
I("the first iv bag on the left", pick(O("iv bag"), af=["leftmost"]),
  scene=S(*row("iv bag", 3, y0=0.25, dy=-0.25, size=SZ["iv bag"])),
  out=["defer"], note="README: first on the left = leftmost; the camera's left is the robot's right, frames disagree")

sec(H, "superlative", "hospital-ward")
I("Get me the biggest of the gauze packs.", pick(O("gauze pack"), af=["largest"]),
  scene=S(b("gauze-pack_1", 0.45, 0.25, size=(0.1, 0.08, 0.02)), b("gauze-pack_2", 0.5, 0.0, size=(0.16, 0.12, 0.03)),
          b("gauze-pack_3", 0.45, -0.25, size=(0.08, 0.06, 0.02))),
  out=["gauze-pack_2"], note="gauze-pack_2 has by far the largest volume")
I("the sharps bin closest to the sink", pick(O("sharps bin"), closest(O("sink"))),
  scene=S(b("sink_1", 0.75, 0.3), b("sharps-bin_1", 0.4, 0.3), b("sharps-bin_2", 0.4, -0.3)),
  out=["sharps-bin_1"], note="sharps-bin_1 is 0.35 m from the sink centre, _2 0.69 m")
I("The syringe nearest you, pass it over.",
  pick(O("syringe"), af=["frontmost"], cue="robot"),
  scene=S(*col("syringe", 3, y=0.0, x0=0.3, dx=0.15, size=SZ["syringe"])),
  out=["syringe_1"], note="README: nearest you = frontmost with the robot cue; syringe_1 has the smallest x")

sec(H, "middle", "hospital-ward")
I("Take the middle specimen tube.", pick(O("specimen tube"), af=["middle"]),
  scene=S(*row("specimen tube", 3, y0=0.2, dy=-0.2, size=SZ["specimen tube"]), cam=False),
  out=["specimen-tube_2"], note="three tubes in one row along y: specimen-tube_2 is between the others")
I("the blood tube in the middle of the rack", pick(O("blood tube"), in_(O("rack")), af=["middle"]),
  scene=S(b("rack_1", 0.55, 0.0, size=(0.3, 0.1, 0.06)),
          b("blood-tube_1", 0.55, 0.1, z=0.05), b("blood-tube_2", 0.55, 0.0, z=0.05), b("blood-tube_3", 0.55, -0.1, z=0.05),
          b("blood-tube_4", 0.35, 0.3), cam=False),
  out=["blood-tube_2"], note="three tubes stand in the rack in a row; blood-tube_2 is the middle one; _4 is outside it")

sec(H, "negation", "hospital-ward")
I("Grab the face mask, not the blue one.", pick(O("face mask", ex=[X("blue")])),
  scene=S(b("face-mask_1", 0.45, 0.2, "blue"), b("face-mask_2", 0.5, -0.2, "white"), b("glove-box_1", 0.7, 0.0, "purple")),
  out=["face-mask_2"], note="the only mask that is not blue is the white one")
I("the IV bag that isn't on the trolley", pick(O("iv bag"), on(O("trolley"), neg=True)),
  scene=S(b("trolley_1", 0.5, 0.2), b("iv-bag_1", 0.5, 0.2, z=0.115), b("iv-bag_2", 0.5, -0.25)),
  out=["iv-bag_2"], note="iv-bag_1 lies on the trolley top (z 0.1); iv-bag_2 lies on the table")
I("Not the purple glove box, the green glove box.", pick(O("glove box", "green", ex=[O("glove box", "purple")])),
  scene=S(b("glove-box_1", 0.45, 0.25, "purple"), b("glove-box_2", 0.45, 0.0, "green"), b("glove-box_3", 0.45, -0.25, "blue")),
  out=["glove-box_2"], note="README: one phrase, the exclude entry keeps its noun; one green box")

sec(H, "exclusion", "hospital-ward")
I("Every vial except the amber one goes in the cold box.",
  put(O("vial", n="all", ex=[X("orange")]), in_(O("cold box"))),
  scene=S(b("vial_1", 0.4, 0.3, "orange"), b("vial_2", 0.4, 0.1, "blue"), b("vial_3", 0.4, -0.1, "blue"),
          b("cold-box_1", 0.65, -0.2)),
  out=[["vial_2", "vial_3"], "cold-box_1", ["vial_2", "vial_3"], "cold-box_1"],
  note="amber = orange; 'every vial' is count all; the two blue vials each go into the cold box")
I("any pill cup but the white ones", pick(O("pill cup", ex=[X("white")])),
  scene=S(b("pill-cup_1", 0.45, 0.2, "white"), b("pill-cup_2", 0.45, 0.0, "white"), b("pill-cup_3", 0.45, -0.2, "pink")),
  out=["pill-cup_3"], note="'any X' is one X; the pink cup is the only one left")

sec(H, "other", "hospital-ward")
I("Put the white mask in the bin and the other mask on the tray.",
  put(O("mask", "white"), in_(O("bin"))), put(O("mask", other=True), on(O("tray"))),
  scene=S(b("mask_1", 0.4, 0.25, "white", size=SZ["face mask"]), b("mask_2", 0.4, -0.05, "green", size=SZ["face mask"]),
          b("bin_1", 0.7, 0.3), b("tray_1", 0.65, -0.25)),
  out=["mask_1", "bin_1", "mask_2", "tray_1"], note="the other mask = the one the first put did not take")

sec(H, "correction", "hospital-ward")
I("Hand me the blue glove box, sorry, the purple one.", pick(O("glove box", "purple")),
  scene=S(b("glove-box_1", 0.45, 0.25, "blue"), b("glove-box_2", 0.45, -0.05, "purple"), b("glove-box_3", 0.65, -0.3, "white")),
  out=["glove-box_2"], note="the corrected colour holds; one purple box")
I("the left syringe -- no, sorry, the right one", pick(O("syringe"), af=["rightmost"]),
  scene=S(*row("syringe", 2, y0=0.15, dy=-0.3, size=SZ["syringe"]), cam=False),
  out=["syringe_2"], note="correction to right; robot frame only: syringe_2 at y -0.15")

sec(H, "coordination", "hospital-ward")
I("Thermometer and the BP cuff onto the obs trolley, ta.",
  put(O("thermometer"), on(O("obs trolley"))), put(O("bp cuff"), on(O("obs trolley"))),
  scene=S(b("thermometer_1", 0.35, 0.25), b("bp-cuff_1", 0.35, -0.2), b("obs-trolley_1", 0.7, 0.0, receptacle=True),
          b("pulse-oximeter_1", 0.35, 0.0)),
  out=["thermometer_1", "obs-trolley_1", "bp-cuff_1", "obs-trolley_1"],
  note="terse coordinated put; the obs trolley is a flat receptacle, each item onto it")
I("put the gauze roll and the saline flush in the drawer",
  put(O("gauze roll"), in_(O("drawer"))), put(O("saline flush"), in_(O("drawer"))),
  scene=S(b("gauze-roll_1", 0.4, 0.2), b("gauze-roll_2", 0.4, -0.2), b("saline-flush_1", 0.3, 0.0), b("drawer_1", 0.7, 0.0)),
  out=["defer"], note="two identical gauze rolls: the first pick is ambiguous, so nothing runs")

sec(H, "plural", "hospital-ward")
I("Both saline flushes go on the tray please",
  put(O("saline flush", n=2), on(O("tray"))),
  scene=S(b("saline-flush_1", 0.35, 0.25), b("saline-flush_2", 0.35, 0.05), b("syringe_1", 0.35, -0.2),
          b("tray_1", 0.65, -0.1)),
  out=[["saline-flush_1", "saline-flush_2"], "tray_1", ["saline-flush_1", "saline-flush_2"], "tray_1"],
  note="exactly two saline flushes; each goes onto the tray")
I("Pop the three gauze rolls in the drawer.", put(O("gauze roll", n=3), in_(O("drawer"))),
  scene=S(b("gauze-roll_1", 0.4, 0.2), b("gauze-roll_2", 0.4, -0.05), b("drawer_1", 0.7, 0.0)),
  out=["defer"], note="three asked for, the table holds two: the count does not match")

sec(H, "ellipsis", "hospital-ward")
I("Put the blood tube in the rack, and the specimen pot as well.",
  put(O("blood tube"), in_(O("rack"))), put(O("specimen pot"), in_(DEST)),
  scene=S(b("blood-tube_1", 0.35, 0.2), b("specimen-pot_1", 0.35, -0.15), b("rack_1", 0.7, 0.0), b("cup_1", 0.5, 0.35)),
  out=["blood-tube_1", "rack_1", "specimen-pot_1", "rack_1"], note="'as well' = the same destination")

sec(H, "relation", "hospital-ward")
I("the syringe next to the kidney dish", pick(O("syringe"), nxt(O("kidney dish"))),
  scene=S(b("kidney-dish_1", 0.5, 0.15), b("syringe_1", 0.5, 0.06), b("syringe_2", 0.5, -0.35)),
  out=["syringe_1"], note="syringe_1 lies 2 cm from the dish's side; syringe_2 is 0.4 m away")
I("get me the pill cup between the water jug and the specimen pot",
  pick(O("pill cup"), *between(O("water jug"), O("specimen pot"))),
  scene=S(b("water-jug_1", 0.5, 0.3), b("specimen-pot_1", 0.5, -0.1), b("pill-cup_1", 0.5, 0.1),
          b("pill-cup_2", 0.5, -0.35)),
  out=["pill-cup_1"], note="pill-cup_1 sits on the line between jug and pot; pill-cup_2 is beyond the pot")

sec(H, "region", "hospital-ward")
I("Take the pill organiser from the back of the table.", pick(O("pill organiser"), on(T("back"))),
  scene=S(table(), b("pill-organiser_1", 0.85, 0.1), b("pill-organiser_2", 0.25, -0.1), cam=False),
  out=["pill-organiser_1"], note="robot frame only: the back half is x > 0.5; pill-organiser_1 at x 0.85")

sec(H, "part", "hospital-ward")
I("Put the wristband in the top drawer of the med cart.",
  put(O("wristband"), in_(O("drawer", part="top drawer", of=O("med cart")))),
  scene=S(b("wristband_1", 0.3, -0.2), b("med-cart_1", 0.7, 0.2, graspable=False),
          b("drawer_1", 0.47, 0.2, part_of="med-cart_1", part="top drawer", size=(0.06, 0.38, 0.1), z=0.4,
            receptacle=True, graspable=False),
          b("drawer_2", 0.47, 0.2, part_of="med-cart_1", part="bottom drawer", size=(0.06, 0.38, 0.1), z=0.15,
            receptacle=True, graspable=False)),
  out=["wristband_1", "drawer_1"], note="the med cart declares a top and a bottom drawer")

sec(H, "unparsed", "hospital-ward")
I("Get the IV bag that's half empty", pick(O("iv bag"), un=["half empty"]),
  scene=S(b("iv-bag_1", 0.45, 0.2), b("iv-bag_2", 0.45, -0.2)),
  out=["defer"], note="'half empty' has no slot: reported, the pick does not execute")

sec(H, "verb-unsupported", "hospital-ward")
I("Wipe down the trolley.", err=True,
  scene=S(b("trolley_1", 0.5, 0.0)), out=["defer"], note="wiping is no pick or place: an error, nothing runs")

sec(H, "politeness", "hospital-ward")
I("Be a darling and fetch me the water jug, thanks ever so.", pick(O("water jug")),
  scene=S(b("water-jug_1", 0.5, 0.2), b("cup_1", 0.45, -0.1), b("cup_2", 0.6, -0.3)),
  out=["water-jug_1"], note="request frame and closer consumed; one water jug")

sec(H, "typo", "hospital-ward")
I("pass the stethoscpoe pls", pick(O("stethoscope")),
  scene=S(b("stethoscope_1", 0.5, 0.15), b("thermometer_1", 0.45, -0.2), b("thermometer_2", 0.65, -0.3)),
  out=["stethoscope_1"], note="'stethoscpoe' is a typo of stethoscope; one stethoscope")

sec(H, "cue-scope", "hospital-ward")
I("From where you are, the left pill cup into the right kidney dish.",
  put(O("pill cup"), in_(O("kidney dish")), af=["leftmost"], daf=["rightmost"], cue="robot"),
  scene=S(b("pill-cup_1", 0.35, 0.2), b("pill-cup_2", 0.35, -0.1),
          b("kidney-dish_1", 0.7, 0.25), b("kidney-dish_2", 0.7, -0.25)),
  out=["pill-cup_1", "kidney-dish_2"], note="the robot cue holds for both steps: left = +y (pill-cup_1), right dish = -y")

# ================================================================ music-shop

sec(H, "plain", "music-shop")
I("Can I have the capo?", pick(O("capo")),
  scene=S(b("capo_1", 0.5, 0.1), b("guitar-pick_1", 0.45, -0.15), b("guitar-pick_2", 0.45, -0.3)),
  out=["capo_1"], note="one capo")
I("grab that rosin for me would you", pick(O("rosin")),
  scene=S(b("rosin_1", 0.45, 0.2), b("rosin_2", 0.45, -0.2), b("harmonica_1", 0.65, 0.0)),
  out=["defer"], note="two identical cakes of rosin: 'that' points at nothing the robot can tell")
I("Harmonica please.", pick(O("harmonica")),
  scene=S(b("harmonica_1", 0.5, 0.0), b("capo_1", 0.4, 0.25), b("capo_2", 0.4, -0.25)),
  out=["harmonica_1"], note="a bare referring phrase is a pick; one harmonica")

sec(H, "ordinal", "music-shop")
I("Hand me the fourth guitar pick from the right.", pick(O("guitar pick"), af=[("rightmost", 4)]),
  scene=S(*row("guitar pick", 5, y0=0.36, dy=-0.18, size=SZ["guitar pick"]), cam=False),
  out=["guitar-pick_2"], note="robot frame only: from the right (-y) _5, _4, _3, then _2")
I("the 2nd drumstick from the front", pick(O("drumstick"), af=[("frontmost", 2)]),
  scene=S(*col("drumstick", 3, y=0.0, x0=0.3, dx=0.12, size=(0.02, 0.4, 0.02)), cam=False),
  out=["drumstick_2"], note="robot frame only: front = small x; drumstick_2 is the second")

sec(H, "superlative", "music-shop")
I("the smallest of those tuners", pick(O("tuner"), af=["smallest"]),
  scene=S(b("tuner_1", 0.45, 0.25, size=(0.07, 0.06, 0.03)), b("tuner_2", 0.45, 0.0, size=(0.04, 0.03, 0.02)),
          b("tuner_3", 0.45, -0.25, size=(0.1, 0.07, 0.05))),
  out=["tuner_2"], note="'of those' restates the set (no count); tuner_2 is the smallest")
I("the slide that's closest to the amp", pick(O("slide"), closest(O("amp"))),
  scene=S(b("amp_1", 0.7, -0.2), b("slide_1", 0.45, 0.3), b("slide_2", 0.5, -0.15)),
  out=["slide_2"], note="slide_2 is 0.21 m from the amp, slide_1 0.56 m")

sec(H, "middle", "music-shop")
I("Could you pass me the middle harmonica", pick(O("harmonica"), af=["middle"]),
  scene=S(*row("harmonica", 3, y0=0.25, dy=-0.25, size=SZ["harmonica"]), cam=False),
  out=["harmonica_2"], note="three in a row; harmonica_2 is the middle one")

sec(H, "negation", "music-shop")
I("Not the black strap, the brown one.", pick(O("strap", "brown", ex=[O("strap", "black")])),
  scene=S(b("strap_1", 0.45, 0.25, "black"), b("strap_2", 0.45, 0.0, "brown"), b("strap_3", 0.45, -0.25, "red")),
  out=["strap_2"], note="one brown strap")
I("the tin that's not on the shelf", pick(O("tin"), on(O("shelf"), neg=True)),
  scene=S(b("shelf_1", 0.6, 0.2), b("tin_1", 0.6, 0.2, z=0.06), b("tin_2", 0.45, -0.25)),
  out=["tin_2"], note="tin_1 stands on the shelf top (z 0.03); tin_2 on the table")

sec(H, "exclusion", "music-shop")
I("Any of the patch cables, just not the red ones.", pick(O("patch cable", ex=[X("red")])),
  scene=S(b("patch-cable_1", 0.4, 0.25, "red"), b("patch-cable_2", 0.4, 0.0, "red"), b("patch-cable_3", 0.6, -0.2, "yellow")),
  out=["patch-cable_3"], note="'any of the Xs' is one X; only the yellow cable is not red")
I("every drumstick apart from the white ones into the bucket",
  put(O("drumstick", n="all", ex=[X("white")]), in_(O("bucket"))),
  scene=S(b("drumstick_1", 0.3, 0.3, "white"), b("drumstick_2", 0.3, 0.25, "white"),
          b("drumstick_3", 0.4, 0.0, "black"), b("drumstick_4", 0.4, -0.05, "black"), b("bucket_1", 0.7, -0.3)),
  out=[["drumstick_3", "drumstick_4"], "bucket_1", ["drumstick_3", "drumstick_4"], "bucket_1"],
  note="'apart from' = except; the two black sticks go into the bucket one by one")

sec(H, "other", "music-shop")
I("Put the blue reed box on the shelf and the other reed box in the drawer.",
  put(O("reed box", "blue"), on(O("shelf"))), put(O("reed box", other=True), in_(O("drawer"))),
  scene=S(b("reed-box_1", 0.35, 0.2, "blue"), b("reed-box_2", 0.35, -0.1, "yellow"), b("shelf_1", 0.7, 0.25),
          b("drawer_1", 0.7, -0.25)),
  out=["reed-box_1", "shelf_1", "reed-box_2", "drawer_1"], note="the other reed box = the yellow one")

sec(H, "correction", "music-shop")
I("Grab the metronome on the left, no, the right one, my bad.", pick(O("metronome"), af=["rightmost"]),
  scene=S(*row("metronome", 2, y0=0.2, dy=-0.4, size=SZ["metronome"]), cam=False),
  out=["metronome_2"], note="corrected to the right; robot frame only: metronome_2 at y -0.2")

sec(H, "coordination", "music-shop")
I("Pop the capo and the clip-on tuner in the gig bag.",
  put(O("capo"), in_(O("gig bag"))), put(O("clip-on tuner"), in_(O("gig bag"))),
  scene=S(b("capo_1", 0.35, 0.2), b("clip-on-tuner_1", 0.35, -0.05), b("pedal-tuner_1", 0.35, -0.3),
          b("gig-bag_1", 0.7, 0.0, receptacle=True)),
  out=["capo_1", "gig-bag_1", "clip-on-tuner_1", "gig-bag_1"], note="a pedal tuner is no clip-on tuner; both go in the bag")

sec(H, "plural", "music-shop")
I("Chuck all the drumsticks in the bucket please", put(O("drumstick", n="all"), in_(O("bucket"))),
  scene=S(b("drumstick_1", 0.35, 0.2), b("drumstick_2", 0.35, 0.1), b("bucket_1", 0.7, -0.2), b("capo_1", 0.4, -0.2)),
  out=[["drumstick_1", "drumstick_2"], "bucket_1", ["drumstick_1", "drumstick_2"], "bucket_1"],
  note="all = both drumsticks here, each into the bucket")
I("grab both harmonicas", pick(O("harmonica", n=2)),
  scene=S(*row("harmonica", 2, y0=0.2, dy=-0.4, size=SZ["harmonica"])),
  out=[["harmonica_1", "harmonica_2"], "defer"], note="one gripper: the first harmonica is picked, the second waits")

sec(H, "ellipsis", "music-shop")
I("Put the rosin on the shelf and the valve oil next to it.",
  put(O("rosin"), on(O("shelf"))), put(O("valve oil"), nxt(DEST)),
  scene=S(b("rosin_1", 0.35, 0.2), b("valve-oil_1", 0.35, -0.15), b("shelf_1", 0.7, 0.0), b("tin_1", 0.4, 0.35)),
  out=["rosin_1", "shelf_1", "valve-oil_1", "shelf_1"], note="'next to it' = next to the previous destination")

sec(H, "relation", "music-shop")
I("the harmonica behind the metronome", pick(O("harmonica"), behind(O("metronome"))),
  scene=S(b("metronome_1", 0.45, 0.0), b("harmonica_1", 0.65, 0.0), b("harmonica_2", 0.45, 0.3), cam=False),
  out=["harmonica_1"], note="robot frame only: behind = farther (+x) along the same line; harmonica_2 is to the side")

sec(H, "region", "music-shop")
I("Put the tuner on the right side of the counter.", put(O("tuner"), on(T("right"))),
  scene=S(table(), b("tuner_1", 0.35, 0.3), b("capo_1", 0.4, -0.1), b("capo_2", 0.5, 0.1), cam=False),
  out=["tuner_1", "table_1"], note="the counter is the table (README); robot frame only")

sec(H, "part", "music-shop")
I("Drop the slide into the front pocket of the gig bag.",
  put(O("slide"), in_(O("pocket", part="front pocket", of=O("gig bag")))),
  scene=S(b("slide_1", 0.3, -0.2), b("gig-bag_1", 0.6, 0.2, receptacle=True),
          b("pocket_1", 0.45, 0.2, part_of="gig-bag_1", part="front pocket", z=0.095, receptacle=True, graspable=False),
          b("pocket_2", 0.75, 0.2, part_of="gig-bag_1", part="back pocket", z=0.095, receptacle=True, graspable=False)),
  out=["slide_1", "pocket_1"], note="the gig bag declares a front and a back pocket")

sec(H, "multiword", "music-shop")
I("Grab the string winder.", pick(O("string winder")),
  scene=S(b("string-winder_1", 0.5, 0.0), b("string-pack_1", 0.4, 0.25), b("string-pack_2", 0.4, -0.25)),
  out=["string-winder_1"], note="a string pack is no string winder")

sec(H, "attribute", "music-shop")
I("the wooden metronome please", pick(O("metronome", m="wood")),
  scene=S(b("metronome_1", 0.5, 0.2, material="wood"), b("metronome_2", 0.5, -0.2, material="plastic")),
  out=["metronome_1"], note="wooden = material wood")

sec(H, "comparative", "music-shop")
I("the speaker that's taller than the amp", pick(O("speaker"), A("taller_than", O("amp"))),
  scene=S(b("amp_1", 0.6, 0.0), b("speaker_1", 0.45, 0.3, size=(0.2, 0.2, 0.32)),
          b("speaker_2", 0.45, -0.3, size=(0.15, 0.15, 0.14))),
  out=["speaker_1"], note="the amp is 0.22 m tall; speaker_1 0.32 m, speaker_2 0.14 m")

sec(H, "cue-scope", "music-shop")
I("Leftmost capo into the tin, from my side.", put(O("capo"), in_(O("tin")), af=["leftmost"], cue="user"),
  scene=S(b("capo_1", 0.4, 0.2), b("capo_2", 0.4, -0.2), b("tin_1", 0.7, 0.0)),
  out=["capo_2", "tin_1"], note="from my side = user cue, read in the camera (no posed user): its left is -y")

sec(H, "frame-conflict", "music-shop")
I("Take the left harmonica, from my view and from yours.",
  pick(O("harmonica"), af=["leftmost"], conflict=("user", "robot")),
  scene=S(*row("harmonica", 2, y0=0.2, dy=-0.4, size=SZ["harmonica"])),
  out=["defer"], note="two views named for one side: a frame conflict, asked about")

sec(H, "pronoun", "music-shop")
I("Grab the tuner and stick it in the drawer.", put(O("tuner"), in_(O("drawer"))),
  scene=S(b("tuner_1", 0.4, 0.2), b("drawer_1", 0.7, -0.1), b("capo_1", 0.4, -0.2)),
  out=["tuner_1", "drawer_1"], note="'it' = the held tuner")

sec(H, "verb", "music-shop")
I("Stash the harmonica in the display case.", put(O("harmonica"), in_(O("display case"))),
  scene=S(b("harmonica_1", 0.35, 0.1), b("display-case_1", 0.7, -0.1, receptacle=True), b("capo_1", 0.35, -0.25)),
  out=["harmonica_1", "display-case_1"], note="stash X in Y = put")

sec(H, "verb-unsupported", "music-shop")
I("Tune the ukulele.", err=True, scene=S(b("ukulele_1", 0.5, 0.0)), out=["defer"],
  note="tuning is no pick or place: an error")
I("Put the capo on the shelf and then restring the ukulele.",
  put(O("capo"), on(O("shelf"))), top=["restring the ukulele"],
  scene=S(b("capo_1", 0.35, 0.2), b("shelf_1", 0.7, -0.1), b("ukulele_1", 0.45, -0.35)),
  out=["capo_1", "shelf_1"], note="the trailing unsupported step is reported; the put does not depend on it")

sec(H, "typo", "music-shop")
I("hand me the metronme", pick(O("metronome")),
  scene=S(b("metronome_1", 0.5, 0.2), b("harmonica_1", 0.45, -0.2), b("harmonica_2", 0.6, -0.3)),
  out=["metronome_1"], note="'metronme' is a typo; one metronome")

sec(H, "politeness", "music-shop")
I("Would you mind passing me the rosin, cheers mate", pick(O("rosin")),
  scene=S(b("rosin_1", 0.5, 0.15), b("valve-oil_1", 0.45, -0.2), b("valve-oil_2", 0.6, -0.3)),
  out=["rosin_1"], note="request frame, thanks and vocative consumed; one rosin")

sec(H, "unparsed", "music-shop")
I("the guitar pick with the skull on it", pick(O("guitar pick"), un=["skull on it"]),
  scene=S(*row("guitar pick", 3, y0=0.2, dy=-0.2, size=SZ["guitar pick"])),
  out=["defer"], note="a printed design has no slot: reported, nothing runs")

# ================================================================ more plain requests (both voices)

sec(H, "plain", "hospital-ward")
I("Put the saline bag on the obs trolley.", put(O("saline bag"), on(O("obs trolley"))),
  scene=S(b("saline-bag_1", 0.35, 0.25), b("iv-bag_1", 0.35, 0.0), b("iv-bag_2", 0.35, -0.25),
          b("obs-trolley_1", 0.75, 0.0, receptacle=True)),
  out=["saline-bag_1", "obs-trolley_1"], note="one saline bag; IV bags are another name")
I("Can I get the pill organiser", pick(O("pill organiser")),
  scene=S(b("pill-organiser_1", 0.45, 0.2), b("pill-organiser_2", 0.45, -0.2)),
  out=["defer"], note="two identical pill organisers")
I("Sharps bin, please, quickly.", pick(O("sharps bin")),
  scene=S(b("sharps-bin_1", 0.5, 0.15), b("glove-box_1", 0.45, -0.2, "blue"), b("glove-box_2", 0.7, -0.25, "purple")),
  out=["sharps-bin_1"], note="a single manner word is consumed; one sharps bin")

sec(H, "plain", "music-shop")
I("put the capo in the drawer, thanks", put(O("capo"), in_(O("drawer"))),
  scene=S(b("capo_1", 0.35, 0.2), b("drawer_1", 0.7, -0.1), b("guitar-pick_1", 0.35, -0.2)),
  out=["capo_1", "drawer_1"], note="one capo, one drawer")
I("Can you grab me the drum key", pick(O("drum key")),
  scene=S(b("drum-key_1", 0.5, 0.0), b("guitar-pick_1", 0.45, 0.25), b("guitar-pick_2", 0.45, -0.25)),
  out=["drum-key_1"], note="one drum key")
I("the ukulele", pick(O("ukulele")),
  scene=S(b("ukulele_1", 0.45, 0.2), b("ukulele_2", 0.45, -0.2)),
  out=["defer"], note="two identical ukuleles")
