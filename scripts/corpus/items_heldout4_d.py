"""Heldout4 split (session 5, the third fresh split, untouched), part D (author B): ordinals,
superlatives, middle, comparatives, negation, exclusion, "other".

Written by one author (F5) who never ran the parser, the grounder or a bench on these items
and did not read the parser's source, its tests, any corpus jsonl or another items file's
sentences. Every expected program is written from the schema's meaning
(``refguard/language/query.py``, interfaces.md section 3) and data/corpus/README.md's
conventions. Ids run heldout4-<class>-101.. (part A-C uses 001-099). Scene frames as in
kit.py: robot left = +y, front = nearer the robot (small x); the standard camera stands
across the table (its left = -y), so an uncued directional word defers when the two frames
disagree and ``cam=False`` leaves the robot frame only.

Voices, all new to the corpus: ``refexp`` (short crowd-written referring expressions of the
RefCOCO / OCID-Ref kind, often a bare noun phrase, typos and dropped articles kept),
``benchmark-paraphrase-3`` (task language in the style of Language-Table, CLIPort / Ravens,
VIMA, Sr3D / Nr3D, ARNOLD and Open-X, reworded by hand), ``physio`` (a rehab / care
assistant), ``librarian``, ``tailor`` (a sewing table), ``hedging`` (an unsure speaker) and
``dictation`` (spoken punctuation, spelled-out numbers).

Conventions applied in parts D-F beyond data/corpus/README.md (each consistent with it):

- Hedges are fillers, consumed like politeness: "I think", "I guess", "maybe", "probably",
  "perhaps", "not sure,", "I'm not sure but", "if I remember right", "or so", a trailing
  "?" . "not sure" is not a negation. A hedged colour word is the colour: "blue-ish",
  "bluish", "kind of blue", "sort of red" -> colour blue / red (the hedge is consumed; this
  differs from a reported modifier, where degree words belong to its span).
- Spoken punctuation is formatting, consumed: "comma", "period", "full stop", "question
  mark", "new line", "colon", "exclamation mark". Spelled-out numbers are numbers: "the two
  mugs" -> count 2, "three blocks" -> count 3, "number two" is not used.
- An ordinal written as digits ("2nd", "3rd") is the ordinal; "X second from the right"
  = "the second X from the right". "the X second closest to the robot" = frontmost rank 2
  with cue robot (like "nearest the robot").
- "not the blue band, the green band": one phrase, the positive description with the
  excluded one as an ``exclude`` entry that keeps its noun ({band, blue}), as in the
  README's "not the red cup, the other one".
- "the other X" with no earlier primitive in the program still sets ``other`` (nothing to
  contrast with: the grounder must defer).
- Comparatives of size against an anchor: "bigger / larger than" -> ``larger_than``,
  "smaller than" -> ``smaller_than``, "taller than" -> ``taller_than``; "the bigger of the
  two X" / "the bigger one of the two X" -> anchor-free ``largest`` (no count).
- Words with no slot in the schema are reported (weight: "heavier", "lightest"; length:
  "longest"; condition: "chipped", "overdue", "torn"; contents: "of red thread").
- Table regions as a source or destination take relation ``on`` (the table is a
  support): "on the left side of the table" / "in the middle of the table" / "from the
  table centre" -> ``on`` a table phrase with that region.
- A coordinated object list sharing one stated destination ("put the chalk and the pins in
  the tin") repeats the destination phrase on each pair's place (each pair is grounded in
  turn, the same landmark); ``{ref: destination}`` is kept for a destination the second
  conjunct does not restate ("... and the thimble too", "... next to it", "... to its right").
- A part is written with its category (the head noun), ``part`` = its name as said and
  ``part_of`` only when the parent is named: "the top shelf" -> category shelf, part "top
  shelf"; "the bottom drawer of the sewing cabinet" -> drawer, part "bottom drawer",
  part_of sewing cabinet.
- "select / choose / find" in Sr3D / Nr3D-style referring tasks are not used; their
  referring phrases appear bare (a bare phrase is a pick).
- A frame conflict lists the cues in the order they are said.
- "the X by the Y" = near the Y.
- Place verbs beyond the README's: "pop / drop / shelve / stack X in / on Y" = put X in / on Y;
  "bring X over", "fetch me X", "lift X" = pick X.
"""
# flake8: noqa
from build import I, sec
from kit import *

H = "heldout4"
F = 101

# ----------------------------------------------------------------------------- ordinals
sec(H, "ordinal", "refexp", first=F)
I("second mug from left", pick(O("mug"), af=[("leftmost", 2)]),
  scene=S(*row("mug", 4), cam=False), out=["mug_2"], note="robot frame only: from +y mug_1, mug_2")
I("bowl second from right", pick(O("bowl"), af=[("rightmost", 2)]),
  scene=S(*row("bowl", 3)), out=["bowl_2"],
  note="three in a row: the second from either end is bowl_2 in the robot and the camera frame")
I("3rd can from the left", pick(O("can"), af=[("leftmost", 3)]),
  scene=S(*row("can", 4)), out=["defer"],
  note="no cue, camera across: robot gives can_3, the camera (left = -y) can_2")
I("plate second closest to the robot", pick(O("plate"), af=[("frontmost", 2)], cue="robot"),
  scene=S(*col("plate", 3, dx=0.22)), out=["plate_2"], note="closest to the robot = frontmost, robot cue; rank 2 = plate_2")

sec(H, "ordinal", "librarian", first=F)
I("pull the fourth book from the right off the cart", pick(O("book"), on(O("cart")), af=[("rightmost", 4)]),
  scene=S(o("cart_1", 0.5, 0.0, size=(0.3, 0.6, 0.1), receptacle=True),
          *row("book", 5, y0=0.2, dy=-0.1, size=(0.15, 0.03, 0.22), z=0.21), cam=False),
  out=["book_2"], note="'off the cart' = on the cart (support); from the robot's right book_5, 4, 3, 2")
I("the last book on the shelf", pick(O("book"), on(O("shelf")), af=["last"]),
  scene=S(o("shelf_1", 0.6, 0.0, size=(0.25, 0.7, 0.02), receptacle=True),
          *row("book", 4, x=0.6, y0=0.24, dy=-0.16, size=(0.15, 0.03, 0.22), z=0.13), cam=False),
  out=["defer"], note="'last' with no end named: either end of the row, so no confident referent")

sec(H, "ordinal", "physio", first=F)
I("pass me the second exercise band from your left", pick(O("exercise band"), af=[("leftmost", 2)], cue="robot"),
  scene=S(*row("exercise band", 4, size=(0.15, 0.05, 0.02))), out=["exercise-band_2"],
  note="'your left' = robot frame although the camera is present")

sec(H, "ordinal", "tailor", first=F)
I("hand me the third spool from the front", pick(O("spool"), af=[("frontmost", 3)]),
  scene=S(*col("spool", 4), cam=False), out=["spool_3"], note="robot front = small x: spool_1, 2, 3")

sec(H, "ordinal", "hedging", first=F)
I("I think it's the second cup from the left, maybe?", pick(O("cup"), af=[("leftmost", 2)]),
  scene=S(*row("cup", 3)), out=["cup_2"], note="hedges consumed ('I think it's', 'maybe', '?'); the middle of three in both frames")

sec(H, "ordinal", "dictation", first=F)
I("pick up the second jar from the right period", pick(O("jar"), af=[("rightmost", 2)]),
  scene=S(*row("jar", 4)), out=["defer"],
  note="'period' is spoken punctuation; robot gives jar_3, the camera (right = +y) jar_2")

I("grab the third cup from the left period", pick(O("cup"), af=[("leftmost", 3)]),
  scene=S(*row("cup", 2), cam=False), out=["defer"], note="only two cups: there is no third")

sec(H, "ordinal", "benchmark-paraphrase-3", first=F)
I("put the second block from the left into the pan",
  put(O("block"), in_(O("pan")), af=[("leftmost", 2)]),
  scene=S(*row("block", 3, x=0.4), o("pan_1", 0.65, 0.0, size=(0.25, 0.25, 0.05), receptacle=True)),
  out=["block_2", "pan_1"], note="VIMA-style; of three the second from the left is block_2 in both frames")

# ----------------------------------------------------------------------------- superlatives
sec(H, "superlative", "refexp", first=F)
I("left most blue mug", pick(O("mug", "blue"), af=["leftmost"]),
  scene=S(*row("mug", 4, colors=["red", "blue", "blue", "red"]), cam=False), out=["mug_2"],
  note="'left most' = leftmost; the red mug_1 is further left but not blue")
I("apple thats the biggest", pick(O("apple"), af=["largest"]),
  scene=S(o("apple_1", 0.45, 0.2, size=(0.07, 0.07, 0.07)), o("apple_2", 0.45, 0.0, size=(0.1, 0.1, 0.1)),
          o("apple_3", 0.45, -0.2, size=(0.08, 0.08, 0.08))), out=["apple_2"], note="apple_2 is clearly the largest")
I("cup closest to the kettle", pick(O("cup"), closest(O("kettle"))),
  scene=S(o("kettle_1", 0.55, -0.25, size=(0.2, 0.15, 0.2)), o("cup_1", 0.5, 0.25), o("cup_2", 0.5, -0.05),
          o("cup_3", 0.35, 0.1)), out=["cup_2"], note="centre distances to the kettle: cup_2 .21, cup_3 .40, cup_1 .50")
I("cup nearest u", pick(O("cup"), af=["frontmost"], cue="robot"),
  scene=S(*col("cup", 3, x0=0.32, dx=0.15)), out=["cup_1"], note="'u' = you: nearest the robot, robot cue")
I("far right bottle", pick(O("bottle"), af=["rightmost"]),
  scene=S(*row("bottle", 3), cam=False), out=["bottle_3"], note="'far right' = rightmost; robot frame only (-y)")
I("smalest bowl", pick(O("bowl"), af=["smallest"]),
  scene=S(o("bowl_1", 0.45, 0.22, size=(0.16, 0.16, 0.07)), o("bowl_2", 0.45, 0.0, size=(0.1, 0.1, 0.05)),
          o("bowl_3", 0.45, -0.22, size=(0.13, 0.13, 0.06))), out=["bowl_2"], note="typo corrected: smallest")

sec(H, "superlative", "physio", first=F)
I("give me the smallest therapy ball", pick(O("therapy ball"), af=["smallest"]),
  scene=S(o("therapy-ball_1", 0.45, 0.25, size=(0.2, 0.2, 0.2)), o("therapy-ball_2", 0.4, 0.0, size=(0.12, 0.12, 0.12)),
          o("therapy-ball_3", 0.5, -0.25, size=(0.25, 0.25, 0.25))), out=["therapy-ball_2"], note="diameters .20 .12 .25")

I("grab me the biggest medicine ball", pick(O("medicine ball"), af=["largest"]),
  scene=S(o("medicine-ball_1", 0.45, 0.2, size=(0.2, 0.2, 0.2)), o("medicine-ball_2", 0.45, -0.15, size=(0.202, 0.202, 0.202))),
  out=["defer"], note="diameters 20.0 vs 20.2 cm: a near tie, no confident rank")

sec(H, "superlative", "librarian", first=F)
I("grab the tallest book on the cart", pick(O("book"), on(O("cart")), af=["tallest"]),
  scene=S(o("cart_1", 0.5, 0.1, size=(0.3, 0.5, 0.1), receptacle=True),
          o("book_1", 0.5, 0.25, size=(0.15, 0.03, 0.18), z=0.19), o("book_2", 0.5, 0.1, size=(0.15, 0.03, 0.28), z=0.24),
          o("book_3", 0.5, -0.05, size=(0.15, 0.03, 0.22), z=0.21), o("book_4", 0.45, -0.3, size=(0.15, 0.03, 0.32))),
  out=["book_2"], note="book_4 is taller but stands on the table, not on the cart")

sec(H, "superlative", "tailor", first=F)
I("the pincushion nearest you", pick(O("pincushion"), af=["frontmost"], cue="robot"),
  scene=S(o("pincushion_1", 0.35, 0.1), o("pincushion_2", 0.6, -0.1)), out=["pincushion_1"],
  note="'nearest you' = frontmost in the robot frame; the camera would pick pincushion_2")

sec(H, "superlative", "hedging", first=F)
I("probably the one farthest from the plate?", pick(O("object"), farthest(O("plate"))),
  scene=S(o("plate_1", 0.4, 0.3), o("sponge_1", 0.45, 0.1), o("mug_1", 0.6, -0.3)), out=["mug_1"],
  note="'the one' without a noun = object; the mug is .63 m from the plate, the sponge .21 m")

sec(H, "superlative", "dictation", first=F)
I("grab the tallest bottle comma please", pick(O("bottle"), af=["tallest"]),
  scene=S(o("bottle_1", 0.45, 0.2, size=(0.07, 0.07, 0.22)), o("bottle_2", 0.45, 0.0, size=(0.07, 0.07, 0.3)),
          o("bottle_3", 0.45, -0.2, size=(0.07, 0.07, 0.18))), out=["bottle_2"], note="'comma' is spoken punctuation")

sec(H, "superlative", "benchmark-paraphrase-3", first=F)
I("the can that is farthest from the bowl", pick(O("can"), farthest(O("bowl"))),
  scene=S(o("bowl_1", 0.4, -0.3), o("can_1", 0.4, 0.3), o("can_2", 0.5, -0.05)), out=["can_1"],
  note="Sr3D-style bare referring phrase = pick; can_1 is .6 m away, can_2 .27 m")
I("put the smallest block in the brown box", put(O("block"), in_(O("box", "brown")), af=["smallest"]),
  scene=S(o("block_1", 0.4, 0.25, size=(0.06, 0.06, 0.06)), o("block_2", 0.4, 0.05, size=(0.035, 0.035, 0.035)),
          o("block_3", 0.4, -0.15, size=(0.05, 0.05, 0.05)), o("box_1", 0.65, 0.2, "brown", size=(0.15, 0.15, 0.1)),
          o("box_2", 0.65, -0.2, "white", size=(0.15, 0.15, 0.1))), out=["block_2", "box_1"],
  note="CLIPort packing style; the white box is not brown")

# ----------------------------------------------------------------------------- middle
sec(H, "middle", "refexp", first=F)
I("middle glass", pick(O("glass"), af=["middle"]), scene=S(*row("glass", 3)), out=["glass_2"],
  note="three in a row: glass_2 in every frame")

sec(H, "middle", "librarian", first=F)
I("take the middle book", pick(O("book"), af=["middle"]),
  scene=S(*row("book", 4, size=(0.15, 0.03, 0.22))), out=["defer"], note="four books: no single middle one")

sec(H, "middle", "dictation", first=F)
I("pick up the middle spoon full stop", pick(O("spoon"), af=["middle"]),
  scene=S(*row("spoon", 3, dy=-0.15)), out=["spoon_2"], note="'full stop' is spoken punctuation")

sec(H, "middle", "hedging", first=F)
I("I think the middle green mug?", pick(O("mug", "green"), af=["middle"]),
  scene=S(*col("mug", 3, x0=0.35, dx=0.15, colors=["green", "green", "green"]), o("mug_4", 0.5, 0.3, "red")),
  out=["mug_2"], note="the three green mugs stand in a column (x .35 .50 .65): its middle is mug_2; the red mug is out")

sec(H, "middle", "physio", first=F)
I("the middle cone please", pick(O("cone"), af=["middle"]),
  scene=S(*row("cone", 5, y0=0.24, dy=-0.12)), out=["cone_3"], note="five in a row: cone_3")

# ----------------------------------------------------------------------------- comparatives
sec(H, "comparative", "refexp", first=F)
I("bigger bowl of the 2", pick(O("bowl"), af=["largest"]),
  scene=S(o("bowl_1", 0.45, 0.2, size=(0.18, 0.18, 0.08)), o("bowl_2", 0.45, -0.15, size=(0.11, 0.11, 0.05))),
  out=["bowl_1"], note="'the bigger X of the 2' = largest, no count")
I("the taller bottle", pick(O("bottle"), af=["tallest"]),
  scene=S(o("bottle_1", 0.45, 0.15, size=(0.07, 0.07, 0.18)), o("bottle_2", 0.45, -0.15, size=(0.07, 0.07, 0.26))),
  out=["bottle_2"], note="heights .18 vs .26")

sec(H, "comparative", "librarian", first=F)
I("the box that is bigger than the book", pick(O("box"), A("larger_than", O("book"))),
  scene=S(o("box_1", 0.55, 0.25, size=(0.35, 0.3, 0.25)), o("box_2", 0.4, -0.05, size=(0.06, 0.06, 0.06)),
          o("book_1", 0.45, -0.3, size=(0.2, 0.14, 0.03))), out=["box_1"],
  note="only box_1 is larger than the book; box_2 is a small cube")

sec(H, "comparative", "physio", first=F)
I("the smaller of those two balls", pick(O("ball"), af=["smallest"]),
  scene=S(o("ball_1", 0.45, 0.2, size=(0.22, 0.22, 0.22)), o("ball_2", 0.45, -0.15, size=(0.08, 0.08, 0.08))),
  out=["ball_2"], note="'of those two' adds no count")

sec(H, "comparative", "tailor", first=F)
I("the spool that's taller than the thimble", pick(O("spool"), A("taller_than", O("thimble"))),
  scene=S(o("spool_1", 0.45, 0.2, size=(0.05, 0.05, 0.1)), o("spool_2", 0.45, 0.0, size=(0.05, 0.05, 0.012)),
          o("thimble_1", 0.45, -0.2, size=(0.02, 0.02, 0.03))), out=["spool_1"],
  note="spool_2 is a flat bobbin-height spool, shorter than the thimble")

sec(H, "comparative", "dictation", first=F)
I("the bigger one of the two mugs period", pick(O("mug"), af=["largest"]),
  scene=S(o("mug_1", 0.45, 0.15, size=(0.08, 0.08, 0.08)), o("mug_2", 0.45, -0.15, size=(0.12, 0.12, 0.13))),
  out=["mug_2"], note="'period' spoken punctuation")

sec(H, "comparative", "hedging", first=F)
I("the cup that's, um, smaller than the mug I think", pick(O("cup"), A("smaller_than", O("mug"))),
  scene=S(o("cup_1", 0.45, 0.25, size=(0.06, 0.06, 0.07)), o("cup_2", 0.45, 0.0, size=(0.13, 0.13, 0.15)),
          o("mug_1", 0.45, -0.25, size=(0.09, 0.09, 0.1))), out=["cup_1"], note="cup_2 is bigger than the mug")

# ----------------------------------------------------------------------------- negation
sec(H, "negation", "refexp", first=F)
I("mug not the red one", pick(O("mug", ex=[X("red")])),
  scene=S(o("mug_1", 0.45, 0.15, "red"), o("mug_2", 0.45, -0.15, "white")), out=["mug_2"], note="the red mug is excluded")
I("bowl thats not in the sink", pick(O("bowl"), in_(O("sink"), neg=True)),
  scene=S(o("sink_1", 0.55, 0.2, size=(0.4, 0.3, 0.15), receptacle=True), o("bowl_1", 0.55, 0.2, z=0.04),
          o("bowl_2", 0.4, -0.25)), out=["bowl_2"], note="'thats' = that's; bowl_1 sits inside the sink")
I("spoon not on the plate", pick(O("spoon"), on(O("plate"), neg=True)),
  scene=S(o("plate_1", 0.45, 0.2), o("spoon_1", 0.45, 0.2, z=0.03), o("spoon_2", 0.45, -0.2)), out=["spoon_2"],
  note="spoon_1 lies on the plate")

sec(H, "negation", "librarian", first=F)
I("the book that isn't on the cart", pick(O("book"), on(O("cart"), neg=True)),
  scene=S(o("cart_1", 0.5, 0.2, size=(0.3, 0.4, 0.1), receptacle=True), o("book_1", 0.5, 0.2, z=0.115),
          o("book_2", 0.45, -0.25)), out=["book_2"], note="book_1 lies on the cart")

I("the book that isn't red", pick(O("book", ex=[X("red")])),
  scene=S(o("book_1", 0.45, 0.25, "red"), o("book_2", 0.45, 0.0, "blue"), o("book_3", 0.45, -0.25, "green")),
  out=["defer"], note="two books are not red: ambiguous")

sec(H, "negation", "physio", first=F)
I("not the blue band, the green band please", pick(O("band", "green", ex=[O("band", "blue")])),
  scene=S(o("band_1", 0.45, 0.2, "blue"), o("band_2", 0.45, 0.0, "green"), o("band_3", 0.45, -0.2, "yellow")),
  out=["band_2"], note="a correction marked by 'not' stays an exclusion (README); the green band is the only fit")

sec(H, "negation", "tailor", first=F)
I("the scissors that aren't on the cutting mat", pick(O("scissors"), on(O("cutting mat"), neg=True)),
  scene=S(o("cutting-mat_1", 0.5, 0.15, size=(0.45, 0.6, 0.005), receptacle=True),
          o("scissors_1", 0.5, 0.2, z=0.0125), o("scissors_2", 0.45, -0.3)), out=["scissors_2"],
  note="scissors_1 lies on the mat")

sec(H, "negation", "hedging", first=F)
I("the pen, not the black one I think", pick(O("pen", ex=[X("black")])),
  scene=S(o("pen_1", 0.45, 0.15, "black", size=(0.14, 0.01, 0.01)), o("pen_2", 0.45, -0.15, "blue", size=(0.14, 0.01, 0.01))),
  out=["pen_2"], note="trailing 'I think' is a hedge")

sec(H, "negation", "dictation", first=F)
I("take the cup that is not white period", pick(O("cup", ex=[X("white")])),
  scene=S(o("cup_1", 0.45, 0.2, "white"), o("cup_2", 0.45, 0.0, "white"), o("cup_3", 0.45, -0.2, "green")),
  out=["cup_3"], note="one cup is not white")

sec(H, "negation", "benchmark-paraphrase-3", first=F)
I("the mug that is not next to the laptop", pick(O("mug"), nxt(O("laptop"), neg=True)),
  scene=S(o("laptop_1", 0.6, 0.25, size=(0.3, 0.22, 0.02)), o("mug_1", 0.6, 0.06), o("mug_2", 0.4, -0.3)),
  out=["mug_2"], note="Nr3D-style; mug_1 stands 3.5 cm from the laptop's edge, mug_2 half a metre away")

# ----------------------------------------------------------------------------- exclusion
sec(H, "exclusion", "refexp", first=F)
I("any block exept green", pick(O("block", ex=[X("green")])),
  scene=S(o("block_1", 0.45, 0.15, "green"), o("block_2", 0.45, -0.15, "yellow")), out=["block_2"],
  note="typo: except; a bare colour after 'except' excludes that colour")

sec(H, "exclusion", "librarian", first=F)
I("put all the books except the red one on the cart", put(O("book", n="all", ex=[X("red")]), on(O("cart"))),
  scene=S(o("book_1", 0.35, 0.25, "red"), o("book_2", 0.35, 0.0, "blue"), o("book_3", 0.35, -0.25, "green"),
          o("cart_1", 0.65, 0.0, size=(0.3, 0.6, 0.1), receptacle=True)),
  out=[["book_2", "book_3"], "cart_1", ["book_2", "book_3"], "cart_1"], note="two books remain: one pair each")

sec(H, "exclusion", "physio", first=F)
I("hand me anything but the cane", pick(O("object", ex=[O("cane")])),
  scene=S(o("cane_1", 0.5, 0.2, size=(0.6, 0.04, 0.04)), o("ice-pack_1", 0.45, -0.2, size=(0.2, 0.15, 0.03))),
  out=["ice-pack_1"], note="one object besides the cane")

sec(H, "exclusion", "tailor", first=F)
I("pass me any spool other than the white one", pick(O("spool", ex=[X("white")])),
  scene=S(o("spool_1", 0.45, 0.2, "white"), o("spool_2", 0.45, 0.0, "red"), o("spool_3", 0.45, -0.2, "red")),
  out=["defer"], note="two red spools remain: 'any' still needs one referent")

sec(H, "exclusion", "dictation", first=F)
I("grab everything except the stapler period", pick(O("object", n="all", ex=[O("stapler")])),
  note="'everything' = every object")

sec(H, "exclusion", "hedging", first=F)
I("whichever mug, just not the chipped one", pick(O("mug"), un=["chipped"]),
  scene=S(o("mug_1", 0.45, 0.15), o("mug_2", 0.45, -0.15)), out=["defer"],
  note="'chipped' (condition) has no attribute key: reported (the modifier only), never executes")

sec(H, "exclusion", "benchmark-paraphrase-3", first=F)
I("pack every block except the yellow one into the box", put(O("block", n="all", ex=[X("yellow")]), in_(O("box"))),
  scene=S(o("block_1", 0.4, 0.25, "yellow"), o("block_2", 0.4, 0.05, "red"), o("block_3", 0.4, -0.15, "blue"),
          o("box_1", 0.65, -0.1, size=(0.2, 0.2, 0.1))),
  out=[["block_2", "block_3"], "box_1", ["block_2", "block_3"], "box_1"], note="CLIPort-style; 'pack X into' = put")

# ----------------------------------------------------------------------------- other
sec(H, "other", "benchmark-paraphrase-3", first=F)
I("put the red block in the bowl and the other block in the box",
  put(O("block", "red"), in_(O("bowl"))), put(O("block", other=True), in_(O("box"))),
  scene=S(o("block_1", 0.4, 0.2, "red"), o("block_2", 0.4, -0.2, "blue"), o("bowl_1", 0.65, 0.25),
          o("box_1", 0.65, -0.2, size=(0.15, 0.15, 0.1))), out=["block_1", "bowl_1", "block_2", "box_1"],
  note="Ravens-style; 'the other block' = not the one just placed")

sec(H, "other", "librarian", first=F)
I("put the blue book on the cart and the other book in the return bin",
  put(O("book", "blue"), on(O("cart"))), put(O("book", other=True), in_(O("return bin"))),
  scene=S(o("book_1", 0.35, 0.2, "blue"), o("book_2", 0.35, -0.1, "red"),
          o("cart_1", 0.65, 0.25, size=(0.3, 0.3, 0.1), receptacle=True),
          o("return-bin_1", 0.65, -0.25, size=(0.3, 0.25, 0.2), receptacle=True)),
  out=["book_1", "cart_1", "book_2", "return-bin_1"], note="'return bin' is one name")

sec(H, "other", "physio", first=F)
I("hand me the blue ball, then the other ball", pick(O("ball", "blue")), pick(O("ball", other=True)),
  note="two hand-overs; the second is the ball that was not handed first")

sec(H, "other", "tailor", first=F)
I("put the small scissors in the tin and the other scissors on the mat",
  put(O("scissors", s="small"), in_(O("tin"))), put(O("scissors", other=True), on(O("mat"))),
  scene=S(o("scissors_1", 0.35, 0.2, size_attr="small", size=(0.12, 0.05, 0.01)),
          o("scissors_2", 0.35, -0.15, size_attr="large", size=(0.25, 0.09, 0.02)),
          o("tin_1", 0.65, 0.25, size=(0.15, 0.15, 0.06), receptacle=True),
          o("mat_1", 0.65, -0.2, size=(0.3, 0.3, 0.005), receptacle=True)),
  out=["scissors_1", "tin_1", "scissors_2", "mat_1"], note="the other pair is the large one")

sec(H, "other", "dictation", first=F)
I("move the green cup to the tray comma and the other cup to the sink period",
  put(O("cup", "green"), on(O("tray"))), put(O("cup", other=True), in_(O("sink"))),
  scene=S(o("cup_1", 0.35, 0.2, "green"), o("cup_2", 0.35, -0.1, "white"), o("tray_1", 0.65, 0.25),
          o("sink_1", 0.65, -0.2, size=(0.35, 0.3, 0.15), receptacle=True)),
  out=["cup_1", "tray_1", "cup_2", "sink_1"], note="'to' a support = on, to a container = in (README)")

sec(H, "other", "hedging", first=F)
I("the other mug, I guess", pick(O("mug", other=True)),
  scene=S(o("mug_1", 0.45, 0.15), o("mug_2", 0.45, -0.15)), out=["defer"],
  note="no earlier referent to contrast with: nothing tells the two mugs apart")
