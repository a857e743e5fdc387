"""Heldout6 split (session 5, the third fresh split of the session, untouched), part A
(author F8, ids 001-099 of each class): every class of data/corpus/README.md plus
``correction``, about a quarter of them plain everyday requests.

Voices new to the corpus: ``plumber`` (wrenches, buckets, valves, a toolbox under a sink),
``dj-booth`` (records, turntables, headphones, cables, a crate), ``camping`` (lanterns,
mugs, a camp stove, a backpack, tent pegs), ``hardware-store`` (paint cans, screwdrivers,
hammers, bins, a shelf), ``art-studio`` (brushes, paint tubes, jars, a palette),
``grandparent`` (an older relative on a video call guiding the robot: endearments, slow
explanations, "on my screen"). Every expected program is written by hand from the schema's
meaning (``language/query.py``, interfaces.md) and data/corpus/README.md's conventions,
never from a parser run; the author never ran the parser, the grounder or a bench on these
items and read no other items file's sentences. Scene frames as in kit.py: robot left = +y,
front = nearer the robot (small x); the standard camera stands across the table (its left =
-y, its front = large x). With no cue, a directional word is read in every frame the scene
offers: a scene with the camera whose frames disagree defers; scenes meant to execute a
directional word without a cue have no camera (``cam=False``). Containers and supports that
receive a place are marked ``receptacle: true`` and sized by docs/grounding.md's fit rule.

Conventions applied here beyond data/corpus/README.md (each consistent with it):

- The grandparent sees the table on a video call through the external camera and is not
  posed in the scene: "on my screen" / "on the screen" / "as I see it here" = cue
  ``camera``; "my left" / "from my side" = cue ``user`` (docs/scene.md: with no user pose
  a human-view cue reads in the external camera, so both name the same frame here).
  Endearments ("sweetheart", "dear", "love", "pet") are vocatives, consumed;
  "would you be a dear and" is a request frame like "be a love and".
- Nouns plural in form that name one object (headphones, pliers) are one object: the
  category as said, no count.
- "a roll of tape" names the vessel by its contents like "a spool of thread": category
  ``tape roll``. Categories are the noun phrase as said (lead 07:20, issue 9: "teacup",
  "saucer", "crate" stay as said; the matcher knows the lexicon's synonyms); only attribute
  values take the lexicon's canonical word ("grey" -> gray, "wooden" -> wood, "big" ->
  large).
- DJ / crew openers "yo", "alright", and a closing "cheers" / "thanks a lot" are
  politeness / fillers, consumed; "do me a favour and" is a request frame.
- Verbs: "stow / tuck X in / into Y" = put (like "pop / stack"); "hand me / pass me /
  bring me / fetch X" = pick; "give it to me" after a pick is the handing over, no second
  primitive.
- A work surface named by a trade ("the counter", "the bench", "the workbench") is the
  table: its regions are table regions (README). A scene with a table region holds a
  ``table_1`` object (top at z = 0).
- A plural put ("put all the X in Y") expands into one pick / place pair per member:
  outcomes ``[[members], dest, [members], dest, ...]`` (each member once).
- "the one Grandpa always uses" and other habits / owners are relative clauses the program
  cannot carry: reported from the first content word.
- "sizes in inches" ("2 inch") are measurements: the span is the measurement.
"""

from build import I, sec
from kit import *

H = "heldout6"
#: Sizes of this part's categories not in kit.SIZES (w, d, h in metres).
SZ = {
    "plunger": (0.12, 0.12, 0.45), "bucket": (0.3, 0.3, 0.3), "pipe wrench": (0.3, 0.06, 0.04),
    "wrench": (0.2, 0.05, 0.03), "valve": (0.08, 0.08, 0.06), "toolbox": (0.4, 0.2, 0.2),
    "towel": (0.3, 0.2, 0.01), "washer": (0.03, 0.03, 0.005), "pliers": (0.18, 0.05, 0.02),
    "tape roll": (0.05, 0.05, 0.02), "headphones": (0.18, 0.16, 0.08), "record": (0.3, 0.3, 0.01),
    "turntable": (0.3, 0.3, 0.1), "microphone": (0.2, 0.05, 0.05), "usb stick": (0.05, 0.02, 0.01),
    "crate": (0.35, 0.35, 0.3), "cable": (0.15, 0.15, 0.03), "speaker": (0.2, 0.2, 0.3),
    "power strip": (0.3, 0.06, 0.04), "lantern": (0.15, 0.15, 0.25), "cooler": (0.4, 0.3, 0.35),
    "flashlight": (0.18, 0.04, 0.04), "backpack": (0.3, 0.2, 0.4), "tent peg": (0.18, 0.02, 0.02),
    "kettle": (0.18, 0.15, 0.2), "matches": (0.05, 0.035, 0.015), "pocket": (0.2, 0.05, 0.15),
    "hammer": (0.3, 0.1, 0.04), "bin": (0.35, 0.25, 0.2), "tape measure": (0.08, 0.08, 0.05),
    "drill": (0.25, 0.08, 0.2), "shelf": (0.6, 0.25, 0.02), "paint can": (0.1, 0.1, 0.12),
    "screwdriver": (0.2, 0.03, 0.03), "level": (0.4, 0.05, 0.04), "claw hammer": (0.3, 0.1, 0.04),
    "sledgehammer": (0.45, 0.12, 0.06), "paintbrush": (0.25, 0.03, 0.02), "brush": (0.2, 0.02, 0.02),
    "palette": (0.3, 0.22, 0.01), "tube": (0.15, 0.04, 0.03), "paint tube": (0.15, 0.04, 0.03),
    "pencil": (0.18, 0.01, 0.01), "eraser": (0.05, 0.03, 0.01), "palette knife": (0.2, 0.03, 0.01),
    "rag": (0.25, 0.25, 0.01), "easel": (0.5, 0.4, 0.6), "phone": (0.15, 0.07, 0.01),
    "teacup": (0.09, 0.09, 0.07), "saucer": (0.15, 0.15, 0.02), "remote": (0.18, 0.05, 0.02),
    "vase": (0.12, 0.12, 0.3), "pill box": (0.12, 0.06, 0.03), "biscuit jar": (0.15, 0.15, 0.2),
    "key": (0.05, 0.02, 0.01), "pan": (0.25, 0.25, 0.05), "stove": (0.3, 0.3, 0.1),
    "tray": (0.3, 0.22, 0.03), "mixer": (0.4, 0.3, 0.08),
}


def q(oid: str, x: float, y: float, c: str | None = None, **kw) -> dict:
    """A scene object with this part's default size for its category."""
    cat = kw.get("cat") or oid.rsplit("_", 1)[0].replace("-", " ")
    if "size" not in kw and cat in SZ:
        kw["size"] = SZ[cat]
    return o(oid, x, y, c, **kw)


def R(oid: str, x: float, y: float, c: str | None = None, **kw) -> dict:
    """A destination object (a receptacle)."""
    return q(oid, x, y, c, receptacle=True, **kw)


TABLE = o("table_1", 0.5, 0.0, z=-0.01, receptacle=True)


def NC(*objs, **kw):
    """A scene without the camera: the robot frame only."""
    return S(*objs, cam=False, **kw)


# ============================================================================ plain
sec(H, "plain", "plumber")
I("Hand me the plunger.", pick(O("plunger")),
  scene=S(q("plunger_1", 0.5, 0.15), R("bucket_1", 0.55, -0.25)), out=["plunger_1"],
  note="one plunger: hand me = pick")
I("Put the pipe wrench in the bucket.", put(O("pipe wrench"), in_(O("bucket"))),
  scene=S(q("pipe-wrench_1", 0.35, 0.25), q("wrench_1", 0.35, -0.05), R("bucket_1", 0.65, -0.2)),
  out=["pipe-wrench_1", "bucket_1"], note="pipe wrench is its own category beside the plain wrench; 0.06 m side fits the 0.3 m bucket")
I("Pick up the valve.", pick(O("valve")),
  scene=S(q("valve_1", 0.45, 0.1), q("toolbox_1", 0.6, -0.3)), out=["valve_1"], note="one valve")
sec(H, "plain", "dj-booth")
I("Pass me the headphones.", pick(O("headphones")),
  scene=S(q("headphones_1", 0.45, 0.2), q("mixer_1", 0.6, -0.2)), out=["headphones_1"],
  note="headphones: one object (plural in form), no count")
I("Put the record on the turntable.", put(O("record"), on(O("turntable"))),
  scene=S(q("record_1", 0.3, 0.25), R("turntable_1", 0.65, -0.2)), out=["record_1", "turntable_1"],
  note="the 0.3 m turntable top covers the record's footprint")
I("Pick up the microphone.", pick(O("microphone")),
  scene=S(q("microphone_1", 0.4, -0.1), q("headphones_1", 0.6, 0.25)), out=["microphone_1"], note="one microphone")
I("Put the USB stick in the crate.", put(O("usb stick"), in_(O("crate"))),
  scene=S(q("usb-stick_1", 0.35, 0.2), R("crate_1", 0.65, -0.2)), out=["usb-stick_1", "crate_1"],
  note="category lower case, as said; the stick fits the crate")
sec(H, "plain", "camping")
I("Grab the lantern.", pick(O("lantern")),
  scene=S(q("lantern_1", 0.5, 0.2), q("cooler_1", 0.6, -0.25)), out=["lantern_1"], note="one lantern")
I("Put the mug on the cooler.", put(O("mug"), on(O("cooler"))),
  scene=S(q("mug_1", 0.35, 0.25), R("cooler_1", 0.65, -0.15)), out=["mug_1", "cooler_1"],
  note="the cooler's lid is a support much larger than the mug")
I("Put the flashlight in the backpack.", put(O("flashlight"), in_(O("backpack"))),
  scene=S(q("flashlight_1", 0.35, 0.2), R("backpack_1", 0.65, -0.2)), out=["flashlight_1", "backpack_1"],
  note="0.04 m side fits the 0.2 m backpack opening")
I("Put the pot on the stove.", put(O("pot"), on(O("stove"))),
  scene=S(q("pot_1", 0.35, 0.25), R("stove_1", 0.65, -0.2)), out=["pot_1", "stove_1"],
  note="camp stove 0.3 m top holds the 0.2 m pot")
I("Put the kettle on the cooler.", put(O("kettle"), on(O("cooler"))),
  scene=S(q("kettle_1", 0.3, 0.3), R("cooler_1", 0.65, -0.15)), out=["kettle_1", "cooler_1"],
  note="cooler lid holds the kettle")
sec(H, "plain", "hardware-store")
I("Can you put the hammer in the bin?", put(O("hammer"), in_(O("bin"))),
  scene=S(q("hammer_1", 0.35, 0.25), R("bin_1", 0.65, -0.2)), out=["hammer_1", "bin_1"],
  note="a question asking for a put; 0.1 m side fits the 0.25 m bin")
I("Grab me a tape measure.", pick(O("tape measure")),
  scene=S(q("tape-measure_1", 0.45, -0.15), q("drill_1", 0.55, 0.25)), out=["tape-measure_1"],
  note="'a' with one tape measure in view: that one")
I("Put the drill on the shelf.", put(O("drill"), on(O("shelf"))),
  scene=S(q("drill_1", 0.3, 0.3), R("shelf_1", 0.7, -0.15)), out=["drill_1", "shelf_1"],
  note="shelf top 0.6 x 0.25 covers the drill footprint")
sec(H, "plain", "art-studio")
I("Put the brush in the jar.", put(O("brush"), in_(O("jar"))),
  scene=S(q("brush_1", 0.35, 0.2), R("jar_1", 0.6, -0.2)), out=["brush_1", "jar_1"],
  note="0.02 m brush side fits the 0.08 m jar")
I("Pick up the palette.", pick(O("palette")),
  scene=S(q("palette_1", 0.5, 0.15), q("jar_1", 0.5, -0.3)), out=["palette_1"], note="one palette")
I("Move the sponge to the tray.", put(O("sponge"), on(O("tray"))),
  scene=S(q("sponge_1", 0.35, 0.25), R("tray_1", 0.65, -0.2)), out=["sponge_1", "tray_1"],
  note="'to' a support = on (README)")
I("Put the pencil in the cup.", put(O("pencil"), in_(O("cup"))),
  scene=S(q("pencil_1", 0.35, 0.2), R("cup_1", 0.6, -0.2)), out=["pencil_1", "cup_1"],
  note="0.01 m pencil fits the 0.08 m cup")
sec(H, "plain", "grandparent")
I("Pick up my phone.", pick(O("phone")),
  scene=S(q("phone_1", 0.45, 0.1), q("vase_1", 0.65, -0.25)), out=["phone_1"],
  note="possessive 'my' consumed like 'the'")
I("Put the phone on the book, please.", put(O("phone"), on(O("book"))),
  scene=S(q("phone_1", 0.35, 0.25), R("book_1", 0.65, -0.15)), out=["phone_1", "book_1"],
  note="the book's 0.2 x 0.14 top holds the phone")
I("Put the teacup on the saucer.", put(O("teacup"), on(O("saucer"))),
  scene=S(q("teacup_1", 0.35, 0.2), R("saucer_1", 0.6, -0.2)), out=["teacup_1", "saucer_1"],
  note="categories as said; the 0.15 m saucer covers the 0.09 m teacup")
I("Bring me the remote.", pick(O("remote")),
  scene=S(q("remote_1", 0.4, -0.1), q("vase_1", 0.65, 0.2)), out=["remote_1"], note="bring me = pick")
I("Put the pill box on the tray.", put(O("pill box"), on(O("tray"))),
  scene=S(q("pill-box_1", 0.35, 0.25), R("tray_1", 0.65, -0.15)), out=["pill-box_1", "tray_1"],
  note="multi-word name kept; tray top holds it")

# ============================================================================ ordinal
sec(H, "ordinal", "hardware-store")
I("Grab the third paint can from the left.", pick(O("paint can"), af=[("leftmost", 3)]),
  scene=NC(*row("paint can", 4, y0=0.36, dy=-0.24, size=SZ["paint can"])), out=["paint-can_3"],
  note="no camera: robot frame only; robot-left is +y, so third from the left is paint-can_3")
sec(H, "ordinal", "dj-booth")
I("The second cable from the right, from where you're standing.",
  pick(O("cable"), af=[("rightmost", 2)], cue="robot"),
  scene=S(*row("cable", 4, x=0.45, y0=0.36, dy=-0.24, size=SZ["cable"])), out=["cable_3"],
  note="robot cue; robot right is -y: cable_4 then cable_3 (the camera would read cable_2)")
sec(H, "ordinal", "grandparent")
I("On my screen, it's the first mug on the left.", pick(O("mug"), af=["leftmost"], cue="camera"),
  scene=S(*row("mug", 3, y0=0.25, dy=-0.25)), out=["mug_3"],
  note="camera cue (video call); camera left is -y, so the first on the left is mug_3")
sec(H, "ordinal", "plumber")
I("Second bucket from the left.", pick(O("bucket"), af=[("leftmost", 2)]),
  scene=S(*row("bucket", 4, x=0.55, y0=0.45, dy=-0.3, size=SZ["bucket"])), out=["defer"],
  note="no cue with a camera: robot reads bucket_2, camera reads bucket_3: frames disagree")

# ============================================================================ superlative
sec(H, "superlative", "camping")
I("Take the biggest pot.", pick(O("pot"), af=["largest"]),
  scene=S(q("pot_1", 0.4, 0.25, size=(0.25, 0.25, 0.15)), q("pot_2", 0.45, -0.2, size=(0.18, 0.18, 0.1))),
  out=["pot_1"], note="pot_1 has the larger volume")
sec(H, "superlative", "art-studio")
I("Grab the smallest brush.", pick(O("brush"), af=["smallest"]),
  scene=S(q("brush_1", 0.4, 0.25, size=(0.25, 0.03, 0.03)), q("brush_2", 0.4, 0.0, size=(0.15, 0.015, 0.015)),
          q("brush_3", 0.4, -0.25, size=(0.2, 0.02, 0.02))), out=["brush_2"], note="brush_2 is the smallest box")
sec(H, "superlative", "hardware-store")
I("Hand me the hammer closest to you.", pick(O("hammer"), af=["frontmost"], cue="robot"),
  scene=S(*col("hammer", 2, x0=0.3, dx=0.3, size=SZ["hammer"])), out=["hammer_1"],
  note="'closest to you' = frontmost + robot cue; hammer_1 is nearer the robot")
sec(H, "superlative", "dj-booth")
I("Pass me the tallest speaker.", pick(O("speaker"), af=["tallest"]),
  scene=S(q("speaker_1", 0.5, 0.25), q("speaker_2", 0.5, -0.25)), out=["defer"],
  note="exact tie (near tie): both speakers 0.3 m tall, nothing tells them apart")

# ============================================================================ middle
sec(H, "middle", "camping")
I("Hand me the middle flashlight.", pick(O("flashlight"), af=["middle"]),
  scene=S(*row("flashlight", 3, y0=0.25, dy=-0.25, size=SZ["flashlight"])), out=["flashlight_2"],
  note="middle of a row of three is the same in every frame")
sec(H, "middle", "grandparent")
I("The cup in the middle, love.", pick(O("cup"), af=["middle"]),
  scene=S(*row("cup", 3, x=0.45, y0=0.2, dy=-0.2)), out=["cup_2"], note="'love' a vocative; middle cup")
sec(H, "middle", "dj-booth")
I("Grab the middle one of the three crates.", pick(O("crate"), af=["middle"]),
  scene=S(*row("crate", 3, x=0.55, y0=0.4, dy=-0.4, size=SZ["crate"])), out=["crate_2"],
  note="'one of the three crates' = crate, no count; the middle of a row is frame-free")

# ============================================================================ negation
sec(H, "negation", "plumber")
I("Grab the wrench that's not in the bucket.", pick(O("wrench"), in_(O("bucket"), neg=True)),
  scene=S(R("bucket_1", 0.55, 0.25), q("wrench_1", 0.55, 0.25, z=0.025), q("wrench_2", 0.4, -0.2)),
  out=["wrench_2"], note="wrench_1 lies inside the bucket; the other is on the table")
sec(H, "negation", "dj-booth")
I("Not the red cable, grab the black one.", pick(O("cable", "black", ex=[O("cable", "red")])),
  scene=S(q("cable_1", 0.45, 0.25, "red"), q("cable_2", 0.45, -0.05, "black"), q("headphones_1", 0.6, -0.3)),
  out=["cable_2"], note="a correction marked by 'not' stays an exclusion keeping its noun; one black cable")
sec(H, "negation", "art-studio")
I("Pick the brush that isn't wet.", pick(O("brush"), un=["wet"]),
  scene=S(q("brush_1", 0.4, 0.2), q("brush_2", 0.4, -0.2)), out=["defer"],
  note="wet has no attribute key: a negated modifier reports the modifier only; two brushes")

# ============================================================================ exclusion
sec(H, "exclusion", "hardware-store")
I("Grab any screwdriver except the yellow one.", pick(O("screwdriver", ex=[X("yellow")])),
  scene=S(q("screwdriver_1", 0.45, 0.2, "yellow"), q("screwdriver_2", 0.45, -0.2, "red")),
  out=["screwdriver_2"], note="the yellow one excluded: one left")
sec(H, "exclusion", "camping")
I("Any mug but the metal one.", pick(O("mug", ex=[X(m="metal")])),
  scene=S(q("mug_1", 0.45, 0.2, material="metal"), q("mug_2", 0.45, -0.2, material="plastic")),
  out=["mug_2"], note="metal mug excluded; a bare phrase is a pick")
sec(H, "exclusion", "grandparent")
I("Give me a spoon, not the big one.", pick(O("spoon", ex=[X(s="large")])),
  scene=S(q("spoon_1", 0.45, 0.2, size_attr="large", size=(0.2, 0.04, 0.02)),
          q("spoon_2", 0.45, -0.2, size_attr="small", size=(0.12, 0.03, 0.015))),
  out=["spoon_2"], note="big = large; the detector labels the spoons large / small")

# ============================================================================ other
sec(H, "other", "plumber")
I("Put the red valve in the bucket and the other valve on the towel.",
  put(O("valve", "red"), in_(O("bucket"))), put(O("valve", other=True), on(O("towel"))),
  scene=S(q("valve_1", 0.3, 0.25, "red"), q("valve_2", 0.3, -0.05, "blue"), R("bucket_1", 0.65, 0.2),
          R("towel_1", 0.65, -0.25)),
  out=["valve_1", "bucket_1", "valve_2", "towel_1"], note="other = the valve the first primitive did not take")
sec(H, "other", "dj-booth")
I("Pick up the other headphones.", pick(O("headphones", other=True)),
  scene=S(q("headphones_1", 0.45, 0.2), q("headphones_2", 0.45, -0.2)), out=["defer"],
  note="'other' with no earlier primitive: nothing to contrast with, two candidates")
sec(H, "other", "art-studio")
I("Put the blue tube in the box and the other tube on the palette.",
  put(O("tube", "blue"), in_(O("box"))), put(O("tube", other=True), on(O("palette"))),
  scene=S(q("tube_1", 0.3, 0.25, "blue"), q("tube_2", 0.3, 0.0, "white"), R("box_1", 0.6, 0.3),
          R("palette_1", 0.65, -0.2)),
  out=["tube_1", "box_1", "tube_2", "palette_1"], note="box 0.08 m short side holds the 0.04 m tube; the other tube is tube_2")

# ============================================================================ correction
sec(H, "correction", "plumber")
I("Hand me the pliers, no wait, the wrench.", pick(O("wrench")),
  scene=S(q("pliers_1", 0.45, 0.2), q("wrench_1", 0.45, -0.2)), out=["wrench_1"],
  note="the later phrase replaces the retracted one")
sec(H, "correction", "dj-booth")
I("Put the record in the crate, sorry, on the turntable.", put(O("record"), on(O("turntable"))),
  scene=S(q("record_1", 0.3, 0.3), R("crate_1", 0.7, 0.3), R("turntable_1", 0.65, -0.2)),
  out=["record_1", "turntable_1"], note="the destination is corrected to the turntable")
sec(H, "correction", "grandparent")
I("The blue cup, I mean the green cup.", pick(O("cup", "green")),
  scene=S(q("cup_1", 0.45, 0.2, "blue"), q("cup_2", 0.45, -0.2, "green")), out=["cup_2"],
  note="'I mean' replaces the phrase")

# ============================================================================ coordination
sec(H, "coordination", "camping")
I("Put the lantern and the flashlight in the backpack.",
  put(O("lantern"), in_(O("backpack"))), put(O("flashlight"), in_(O("backpack"))),
  scene=S(q("lantern_1", 0.3, 0.25), q("flashlight_1", 0.3, -0.05), R("backpack_1", 0.65, -0.2)),
  out=["lantern_1", "backpack_1", "flashlight_1", "backpack_1"],
  note="shared destination repeated on each pair; 0.15 m lantern fits the 0.2 m backpack")
sec(H, "coordination", "hardware-store")
I("Put the hammer in the bin and the level on the shelf.",
  put(O("hammer"), in_(O("bin"))), put(O("level"), on(O("shelf"))),
  scene=S(q("hammer_1", 0.3, 0.3), q("level_1", 0.25, 0.05), R("bin_1", 0.7, 0.3), R("shelf_1", 0.7, -0.2)),
  out=["hammer_1", "bin_1", "level_1", "shelf_1"], note="two puts, each its own destination")
sec(H, "coordination", "art-studio")
I("Grab the pencil and the eraser.", pick(O("pencil")), pick(O("eraser")),
  scene=S(q("pencil_1", 0.45, 0.2), q("eraser_1", 0.45, -0.2)), out=["pencil_1", "defer"],
  note="one gripper: the second pick with nothing placed does not execute")

# ============================================================================ plural
sec(H, "plural", "hardware-store")
I("Put all the screwdrivers in the bin.", put(O("screwdriver", n="all"), in_(O("bin"))),
  scene=S(q("screwdriver_1", 0.3, 0.25), q("screwdriver_2", 0.3, 0.0), R("bin_1", 0.65, -0.2)),
  out=[["screwdriver_1", "screwdriver_2"], "bin_1", ["screwdriver_1", "screwdriver_2"], "bin_1"],
  note="all = both screwdrivers: one pick / place pair per member")
sec(H, "plural", "camping")
I("Grab both tent pegs.", pick(O("tent peg", n=2)),
  scene=S(q("tent-peg_1", 0.45, 0.2), q("tent-peg_2", 0.45, -0.1), q("lantern_1", 0.65, -0.3)),
  out=[["tent-peg_1", "tent-peg_2"], "defer"], note="a plural pick with no place: the second member is refused while the first is held")
sec(H, "plural", "dj-booth")
I("Pass me the three USB sticks.", pick(O("usb stick", n=3)),
  scene=S(q("usb-stick_1", 0.45, 0.2), q("usb-stick_2", 0.45, -0.2)), out=["defer"],
  note="three asked, two in the scene: clarify")

# ============================================================================ ellipsis
sec(H, "ellipsis", "art-studio")
I("Put the red tube on the palette and the blue one too.",
  put(O("tube", "red"), on(O("palette"))), put(O("tube", "blue"), on(DEST)),
  scene=S(q("tube_1", 0.3, 0.25, "red"), q("tube_2", 0.3, 0.0, "blue"), R("palette_1", 0.65, -0.2)),
  out=["tube_1", "palette_1", "tube_2", "palette_1"], note="'one' takes tube; 'too' = the same destination")
sec(H, "ellipsis", "plumber")
I("Put the small washer in the cup, and the big one in the bucket.",
  put(O("washer", s="small"), in_(O("cup"))), put(O("washer", s="large"), in_(O("bucket"))),
  scene=S(q("washer_1", 0.3, 0.25, size_attr="small"), q("washer_2", 0.3, 0.05, size_attr="large", size=(0.05, 0.05, 0.006)),
          R("cup_1", 0.65, 0.25), R("bucket_1", 0.65, -0.2)),
  out=["washer_1", "cup_1", "washer_2", "bucket_1"], note="elided noun = washer; big = large")
sec(H, "ellipsis", "grandparent")
I("Put the blue mug on the tray, and the red one on the saucer.",
  put(O("mug", "blue"), on(O("tray"))), put(O("mug", "red"), on(O("saucer"))),
  scene=S(q("mug_1", 0.3, 0.25, "blue"), q("mug_2", 0.3, 0.0, "red"), R("tray_1", 0.65, 0.25),
          R("saucer_1", 0.65, -0.2)),
  out=["mug_1", "tray_1", "mug_2", "saucer_1"], note="elided noun = mug; each its own destination")

# ============================================================================ region
sec(H, "region", "hardware-store")
I("Take the level from the back of the counter.", pick(O("level"), on(T("back"))),
  scene=NC(TABLE, q("level_1", 0.78, 0.1), q("level_2", 0.25, -0.1)), out=["level_1"],
  note="counter = the table; back (robot frame, no camera) = far from the robot")
sec(H, "region", "camping")
I("Put the mug on the left side of the table.", put(O("mug"), on(T("left"))),
  scene=NC(TABLE, q("mug_1", 0.4, -0.2)), out=["mug_1", "table_1"],
  note="table region destination, robot frame only")
sec(H, "region", "plumber")
I("Grab the wrench in the middle of the bench.", pick(O("wrench"), on(T("center"))),
  scene=S(TABLE, q("wrench_1", 0.5, 0.0), q("wrench_2", 0.2, 0.5)), out=["wrench_1"],
  note="bench = table; centre region is frame-free, table region takes on")

# ============================================================================ part
sec(H, "part", "hardware-store")
I("Take the key out of the top drawer of the cabinet.",
  pick(O("key"), in_(O("drawer", part="top drawer", of=O("cabinet")))),
  scene=S(q("cabinet_1", 0.6, 0.2, size=(0.3, 0.3, 0.4)),
          q("drawer_top", 0.6, 0.2, cat="drawer", z=0.3, size=(0.28, 0.28, 0.1), part="top drawer", part_of="cabinet_1"),
          q("drawer_bottom", 0.6, 0.2, cat="drawer", z=0.1, size=(0.28, 0.28, 0.1), part="bottom drawer",
            part_of="cabinet_1"),
          q("key_1", 0.6, 0.2, z=0.26), q("key_2", 0.62, 0.25, z=0.06)),
  out=["key_1"], note="key_1 lies in the top drawer, key_2 in the bottom drawer")
sec(H, "part", "camping")
I("Put the lighter in the front pocket of the backpack.",
  put(O("lighter"), in_(O("pocket", part="front pocket", of=O("backpack")))),
  scene=S(q("lighter_1", 0.35, 0.2, size=(0.03, 0.02, 0.08)), q("backpack_1", 0.65, -0.2, receptacle=True),
          q("pocket_front", 0.475, -0.2, cat="pocket", z=0.1, size=(0.05, 0.2, 0.15), part="front pocket", part_of="backpack_1",
            receptacle=True)),
  out=["lighter_1", "pocket_front"], note="0.02 m lighter fits the 0.05 m pocket; the pocket is a declared part")

sec(H, "part", "plumber")
I("Put the washer in the left compartment of the toolbox.",
  put(O("washer"), in_(O("compartment", part="left compartment", of=O("toolbox")))),
  scene=S(q("washer_1", 0.3, 0.3), q("toolbox_1", 0.6, 0.0, size=(0.2, 0.4, 0.2)),
          q("compartment_l", 0.6, 0.1, z=0.16, part="left compartment", part_of="toolbox_1", receptacle=True),
          q("compartment_r", 0.6, -0.1, z=0.16, part="right compartment", part_of="toolbox_1", receptacle=True)),
  out=["washer_1", "compartment_l"], note="a part's name as said; the 0.03 m washer fits the 0.1 m compartment")

# ============================================================================ relation
sec(H, "relation", "art-studio")
I("Grab the jar next to the palette.", pick(O("jar"), nxt(O("palette"))),
  scene=S(q("palette_1", 0.5, 0.1), q("jar_1", 0.5, -0.11), q("jar_2", 0.3, 0.45)), out=["jar_1"],
  note="jar_1 sits beside the palette, jar_2 far away")
sec(H, "relation", "camping")
I("Grab the mug to the left of the stove.", pick(O("mug"), left(O("stove"))),
  scene=NC(q("mug_1", 0.5, 0.35), q("stove_1", 0.5, 0.0), q("mug_2", 0.5, -0.35)), out=["mug_1"],
  note="no camera: robot-left is +y")
sec(H, "relation", "grandparent")
I("The remote behind the vase, on my screen.", pick(O("remote"), behind(O("vase")), cue="camera"),
  scene=S(q("vase_1", 0.5, 0.0), q("remote_1", 0.3, 0.0), q("remote_2", 0.7, 0.05)), out=["remote_1"],
  note="camera across the table: behind the vase from the camera = nearer the robot (smaller x)")
sec(H, "relation", "hardware-store")
I("Grab the tape measure between the drill and the level.",
  pick(O("tape measure"), *between(O("drill"), O("level"))),
  scene=S(q("drill_1", 0.5, 0.3), q("tape-measure_1", 0.5, 0.05), q("level_1", 0.5, -0.25),
          q("tape-measure_2", 0.25, -0.45)), out=["tape-measure_1"], note="tape-measure_1 lies between them")

# ============================================================================ comparative
sec(H, "comparative", "plumber")
I("Grab the bucket that's bigger than the toolbox.", pick(O("bucket"), A("larger_than", O("toolbox"))),
  scene=S(q("bucket_1", 0.55, 0.3), q("bucket_2", 0.5, -0.05, size=(0.2, 0.2, 0.2)), q("toolbox_1", 0.35, -0.35)),
  out=["bucket_1"], note="volumes: bucket_1 0.027, toolbox 0.016, bucket_2 0.008 m3")
sec(H, "comparative", "art-studio")
I("The bigger of the two jars.", pick(O("jar"), af=["largest"]),
  scene=S(q("jar_1", 0.45, 0.2), q("jar_2", 0.45, -0.2, size=(0.12, 0.12, 0.16))), out=["jar_2"],
  note="'the bigger of the two' = anchor-free largest")
sec(H, "comparative", "camping")
I("Grab the pot that's smaller than the pan.", pick(O("pot"), A("smaller_than", O("pan"))),
  scene=S(q("pot_1", 0.35, 0.3, size=(0.12, 0.12, 0.08)), q("pot_2", 0.35, -0.05), q("pan_1", 0.7, -0.25)),
  out=["pot_1"], note="pan 0.0031 m3; pot_1 0.0012 smaller, pot_2 0.0048 larger")

# ============================================================================ cue-scope
sec(H, "cue-scope", "grandparent")
I("From my side, put the left cup on the right saucer.",
  put(O("cup"), on(O("saucer")), af=["leftmost"], daf=["rightmost"], cue="user"),
  scene=S(q("cup_1", 0.35, 0.2), q("cup_2", 0.35, -0.2), R("saucer_1", 0.65, 0.25), R("saucer_2", 0.65, -0.25)),
  out=["cup_2", "saucer_1"],
  note="the sentence-level user cue covers both primitives; no user pose, so the camera view: its left is -y, its right +y")
sec(H, "cue-scope", "dj-booth")
I("Grab the leftmost record and put it on the right turntable, from where you are.",
  pick(O("record"), af=["leftmost"], cue="robot"), place(HELD, on(O("turntable")), af=["rightmost"], cue="robot"),
  scene=S(q("record_1", 0.25, 0.2), q("record_2", 0.25, -0.2), R("turntable_1", 0.7, 0.3), R("turntable_2", 0.7, -0.3)),
  out=["record_1", "turntable_2"], note="a cue at the end is sentence-level: robot frame for both")
sec(H, "cue-scope", "hardware-store")
I("As you see it, grab the left drill.", pick(O("drill"), af=["leftmost"], cue="robot"),
  scene=S(q("drill_1", 0.5, 0.25), q("drill_2", 0.5, -0.25)), out=["drill_1"],
  note="'as you see it' = robot cue; robot-left is +y")

# ============================================================================ frame-conflict
sec(H, "frame-conflict", "grandparent")
I("The cup on my left, your left.", pick(O("cup"), af=["leftmost"], conflict=("user", "robot")),
  scene=S(q("cup_1", 0.45, 0.2), q("cup_2", 0.45, -0.2)), out=["defer"],
  note="two viewers for one side, in the order said: conflict")
sec(H, "frame-conflict", "dj-booth")
I("Pass me the right microphone, your right, my right.",
  pick(O("microphone"), af=["rightmost"], conflict=("robot", "user")),
  scene=S(q("microphone_1", 0.45, 0.2), q("microphone_2", 0.45, -0.2), user=True), out=["defer"],
  note="robot and user frames disagree; both stated")
sec(H, "frame-conflict", "camping")
I("The left flashlight, your left and my left.", pick(O("flashlight"), af=["leftmost"], conflict=("robot", "user")),
  scene=S(q("flashlight_1", 0.45, 0.2), q("flashlight_2", 0.45, -0.2), user=True), out=["defer"],
  note="two viewers named for one side: conflict, in the order said")

# ============================================================================ politeness
sec(H, "politeness", "grandparent")
I("Would you be a dear and pass me the biscuit jar, sweetheart?", pick(O("biscuit jar")),
  scene=S(q("biscuit-jar_1", 0.45, 0.15), q("teacup_1", 0.45, -0.25)), out=["biscuit-jar_1"],
  note="request frame and vocative consumed")
sec(H, "politeness", "dj-booth")
I("Yo, do me a favour and grab the headphones, cheers.", pick(O("headphones")),
  scene=S(q("headphones_1", 0.45, -0.15), q("record_1", 0.45, 0.3)), out=["headphones_1"],
  note="opener, request frame and thanks consumed")
sec(H, "politeness", "camping")
I("If you don't mind, could you put the kettle on the stove? Thanks a lot.", put(O("kettle"), on(O("stove"))),
  scene=S(q("kettle_1", 0.35, 0.25), R("stove_1", 0.65, -0.2)), out=["kettle_1", "stove_1"],
  note="'if you don't mind' / 'thanks a lot' politeness; 0.3 m stove top holds the kettle")

# ============================================================================ typo
sec(H, "typo", "hardware-store")
I("grab the screwdirver", pick(O("screwdriver")),
  scene=S(q("screwdriver_1", 0.45, 0.1), q("hammer_1", 0.45, -0.3)), out=["screwdriver_1"], note="typo corrected")
sec(H, "typo", "dj-booth")
I("put the recrod on the turntabel", put(O("record"), on(O("turntable"))),
  scene=S(q("record_1", 0.3, 0.3), R("turntable_1", 0.65, -0.2)), out=["record_1", "turntable_1"],
  note="two typos corrected")
sec(H, "typo", "plumber")
I("hand me the plungr", pick(O("plunger")),
  scene=S(q("plunger_1", 0.5, -0.15), q("bucket_1", 0.5, 0.3)), out=["plunger_1"], note="typo corrected")

# ============================================================================ unparsed
sec(H, "unparsed", "plumber")
I("Grab the wrench with the rusty jaw.", pick(O("wrench"), un=["rusty jaw"]),
  scene=S(q("wrench_1", 0.45, 0.2), q("wrench_2", 0.45, -0.2)), out=["defer"],
  note="a part's condition the program cannot carry: reported")
sec(H, "unparsed", "hardware-store")
I("Grab the 2 inch paintbrush.", pick(O("paintbrush"), un=["2 inch"]),
  scene=S(q("paintbrush_1", 0.45, 0.2), q("paintbrush_2", 0.45, -0.2, size=(0.25, 0.05, 0.02))), out=["defer"],
  note="a measurement: the span is the measurement")
sec(H, "unparsed", "art-studio")
I("Pick up the brush with dried paint on it.", pick(O("brush"), un=["dried paint on it"]),
  scene=S(q("brush_1", 0.45, 0.2), q("brush_2", 0.45, -0.2)), out=["defer"],
  note="a with-phrase ending 'on it' is reported whole")
sec(H, "unparsed", "camping")
I("Grab the mug that's still warm.", pick(O("mug"), un=["still warm"]),
  scene=S(q("mug_1", 0.45, 0.2), q("mug_2", 0.45, -0.2)), out=["defer"],
  note="touch word with its degree word: reported")
sec(H, "unparsed", "grandparent")
I("Pass me the mug Grandpa always uses.", pick(O("mug"), un=["Grandpa always uses"]),
  scene=S(q("mug_1", 0.45, 0.2), q("mug_2", 0.45, -0.2)), out=["defer"],
  note="a habit / owner clause: reported from its first content word")
sec(H, "unparsed", "hardware-store")
I("Grab the paint can with the dented lid.", pick(O("paint can"), un=["dented lid"]),
  scene=S(q("paint-can_1", 0.45, 0.2), q("paint-can_2", 0.45, -0.2)), out=["defer"],
  note="a part's condition: reported")
sec(H, "unparsed", "dj-booth")
I("Grab the record I played last.", pick(O("record"), un=["played last"]),
  scene=S(q("record_1", 0.45, 0.25), q("record_2", 0.45, -0.25)), out=["defer"],
  note="what the speaker did earlier: a relative clause the program cannot carry")

# ============================================================================ verb
sec(H, "verb", "hardware-store")
I("Stack the paint can on the shelf.", put(O("paint can"), on(O("shelf"))),
  scene=S(q("paint-can_1", 0.3, 0.3), R("shelf_1", 0.7, -0.15)), out=["paint-can_1", "shelf_1"],
  note="stack X on Y = put")
sec(H, "verb", "camping")
I("Stow the lantern in the backpack.", put(O("lantern"), in_(O("backpack"))),
  scene=S(q("lantern_1", 0.35, 0.25), R("backpack_1", 0.65, -0.2)), out=["lantern_1", "backpack_1"],
  note="stow X in Y = put")
sec(H, "verb", "art-studio")
I("Tuck the pencil into the cup.", put(O("pencil"), in_(O("cup"))),
  scene=S(q("pencil_1", 0.35, 0.2), R("cup_1", 0.6, -0.2)), out=["pencil_1", "cup_1"], note="tuck X into Y = put")

# ============================================================================ verb-unsupported
sec(H, "verb-unsupported", "plumber")
I("Tighten the valve.", err=True, scene=S(q("valve_1", 0.45, 0.0)), out=["defer"],
  note="tighten is no supported action: nothing else asked")
sec(H, "verb-unsupported", "dj-booth")
I("Turn up the volume on the mixer.", err=True, scene=S(q("mixer_1", 0.5, 0.0)), out=["defer"],
  note="an unsupported action only")
sec(H, "verb-unsupported", "camping")
I("Put the pot on the stove and light it.", put(O("pot"), on(O("stove"))), top=["light it"],
  scene=S(q("pot_1", 0.35, 0.25), R("stove_1", 0.65, -0.2)), out=["pot_1", "stove_1"],
  note="the put does not depend on the trailing unsupported clause, which is a top-level span")
sec(H, "verb-unsupported", "art-studio")
I("Unscrew the cap of the paint tube.", err=True, scene=S(q("paint-tube_1", 0.45, 0.0)), out=["defer"],
  note="unscrew is no supported action")

# ============================================================================ pronoun
sec(H, "pronoun", "plumber")
I("Put it in the toolbox.", place(HELD, in_(O("toolbox"))),
  scene=S(q("wrench_1", 0.3, 0.0, z=0.3), R("toolbox_1", 0.6, -0.15), held="wrench_1"), out=["toolbox_1"],
  note="'it' = the held wrench; 0.05 m side fits the 0.2 m toolbox")
sec(H, "pronoun", "art-studio")
I("Pick up the sponge and put it in the bucket.", pick(O("sponge")), place(HELD, in_(O("bucket"))),
  scene=S(q("sponge_1", 0.35, 0.2), R("bucket_1", 0.65, -0.2)), out=["sponge_1", "bucket_1"],
  note="it = the sponge just picked")
sec(H, "pronoun", "grandparent")
I("Take the phone and give it to me.", pick(O("phone")),
  scene=S(q("phone_1", 0.45, 0.15), q("remote_1", 0.45, -0.25)), out=["phone_1"],
  note="'give it to me' is the handing over of the picked phone: no second primitive")

# ============================================================================ multiword
sec(H, "multiword", "plumber")
I("Take the roll of tape out of the toolbox.", pick(O("tape roll"), in_(O("toolbox"))),
  scene=S(R("toolbox_1", 0.6, 0.2), q("tape-roll_1", 0.6, 0.2, z=0.03), q("tape-roll_2", 0.35, -0.25)),
  out=["tape-roll_1"], note="a roll of tape = the multi-word name 'tape roll' (vessel-of rule); the one in the toolbox")
sec(H, "multiword", "hardware-store")
I("Grab the claw hammer.", pick(O("claw hammer")),
  scene=S(q("claw-hammer_1", 0.45, 0.25), q("sledgehammer_1", 0.45, -0.2)), out=["claw-hammer_1"],
  note="claw hammer is a name")
sec(H, "multiword", "dj-booth")
I("Grab the power strip.", pick(O("power strip")),
  scene=S(q("power-strip_1", 0.45, -0.15), q("usb-stick_1", 0.45, 0.25)), out=["power-strip_1"],
  note="power strip is a name")
sec(H, "multiword", "art-studio")
I("Grab the palette knife.", pick(O("palette knife")),
  scene=S(q("palette-knife_1", 0.35, -0.2), q("palette_1", 0.55, 0.2)), out=["palette-knife_1"],
  note="palette knife is a name, not the palette")

# ============================================================================ attribute
sec(H, "attribute", "art-studio")
I("Grab the yellow paint tube.", pick(O("paint tube", "yellow")),
  scene=S(q("paint-tube_1", 0.45, 0.2, "yellow"), q("paint-tube_2", 0.45, -0.2, "blue")), out=["paint-tube_1"],
  note="colour tells the tubes apart")
sec(H, "attribute", "camping")
I("Grab the metal mug.", pick(O("mug", m="metal")),
  scene=S(q("mug_1", 0.45, 0.2, material="ceramic"), q("mug_2", 0.45, -0.2, material="metal")), out=["mug_2"],
  note="material")
sec(H, "attribute", "plumber")
I("Grab the grey bucket.", pick(O("bucket", "gray")),
  scene=S(q("bucket_1", 0.55, 0.25, "gray"), q("bucket_2", 0.55, -0.25, "white")), out=["bucket_1"],
  note="grey labelled with the canonical 'gray'")
sec(H, "attribute", "dj-booth")
I("Grab the wooden crate.", pick(O("crate", m="wood")),
  scene=S(q("crate_1", 0.55, 0.25, material="wood"), q("crate_2", 0.55, -0.25, material="plastic")),
  out=["crate_1"], note="wooden = material wood (attribute values canonical); the category as said")
