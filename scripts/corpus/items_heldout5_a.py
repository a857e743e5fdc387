"""Heldout5 split (session 5, the second fresh split of the session, untouched), part A
(author F6, ids 001-099 of each class): ordinals, superlatives, middle, negation,
exclusion, other, corrections, comparatives.

Voices new to the corpus: ``jeweller`` (beads, rings, tiny trays), ``electronics-repair``
(screws, boards, bins, a soldering bench), ``florist`` (stems, vases, buckets), ``bakery``
(trays, loaves, tins), ``pet-shop`` (bowls, toys, cages), ``blind-user`` (a user who names
objects by touch, by position and by what was said earlier, never by colour). Every
expected program is written by hand from the schema's meaning (``language/query.py``,
interfaces.md) and data/corpus/README.md's conventions, never from a parser run; the author
never ran the parser, the grounder or a bench on these items. Scene frames as in kit.py:
robot left = +y, front = nearer the robot (small x); the standard camera stands across the
table (its left = -y); the user (``S(user=True)``) stands across the table too.

Conventions applied here beyond data/corpus/README.md (each consistent with it):

- Lexicon synonyms are labelled with the lexicon's canonical name, like typos: "loaf" ->
  ``bread``, "pail" -> ``bucket``, "flowerpot" -> ``planter``, "grey" -> ``gray``,
  "wooden" -> ``wood``, "tiny" -> ``small``; the scene's detector labels use the same names.
- Pluralia tantum (pliers, tweezers, tongs) name ONE object: no ``count``; the category is
  the word as said ("pliers").
- Touch and feel words (smooth, rough, cold, warm, heavy, light, sticky, ridged, bumpy,
  soft, squishy, fuzzy) have no attribute key: reported, like texture words. A negated one
  ("not the cold one") reports the modifier only (the README's negated-modifier rule).
- What a speaker said or did earlier ("the one I mentioned", "the one I handed you
  before", "the one I just put down") is a relative clause the program cannot carry: the
  span runs from its first content word ("mentioned", "handed you before", "put down").
- "from where I'm standing" / "on my side" / "from here" (the user speaking) = frame cue
  ``user``, like "from my view".
- "the X nearest me" with no other landmark = anchor-free ``frontmost`` + cue ``user``
  (the README's "closest to me"); the user stands across the table, so it is the X with the
  largest x.
- A purpose aside ("second biggest ring, the one for the display") is a modifier the
  program cannot carry: reported from its first content word ("display").
- Sentence-initial fillers "um,", "ok so", "ok next,", "right," and a trailing "now" are
  consumed; "sitting on" = on.
- Loaves named by their kind ("the rye", "the sourdough") are categories as said (the
  detector's labels); "the bottom one" right after "the top shelf" = the part "bottom
  shelf" (the elided noun is the previous part's).
- Shop nouns that are compound names stay whole: "chew toy", "circuit board", "parts bin",
  "cooling rack", "ring dish", "magnetic tray", "water bowl", "bread knife" (like "pepper
  shaker"); "magnetic" has no attribute key, so it stays in the name.
- A region of a work surface by any name (bench, worktop, "the soldering bench") is a table
  region (README, session 5): "the left end of the bench" -> ``T("left")``; "end" of a
  bench = its side.
- Coordinated objects with one stated destination ("put the clasp and the chain in the box")
  expand into one pick/place pair per object, each repeating the stated destination phrase
  (docs/grounding.md: "the parser expands coordination into pick/place pairs");
  ``{ref: destination}`` only where the destination is not restated at all ("... too", "as
  well", "same with X").
- "same with X" / "same for X" after a put = "X too": ``{ref: destination}`` with the
  previous relation.
- Vocatives and tags "mate", "will ya", "will you", "thx", "cheers" are politeness, consumed.
- A possessive determiner ("my phone") is consumed like "the" (it restricts nothing the
  scene can check); a possessive clause ("the one that's mine") is not used in this part.
- "for me" after a pick ("grab the three lilies for me", "get X down for me") is handing
  over, consumed.
- "back" of return ("put it back in the cage", "back on the rack") is consumed like
  "again": it names no place of its own.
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
BOARD = (0.15, 0.1, 0.015)
VASE = (0.12, 0.12, 0.3)
BUCKET = (0.22, 0.22, 0.28)
TIN = (0.24, 0.13, 0.08)
JAR = (0.09, 0.09, 0.12)

# --------------------------------------------------------------- ordinals
sec(H, "ordinal", "jeweller")
I("pass me the second ring from your left", pick(O("ring"), af=[("leftmost", 2)], cue="robot"),
  scene=S(*row("ring", 4, dy=-0.08, size=RING)), out=["ring_2"],
  note="'your left' = robot frame even with the camera across; from +y: ring_1, ring_2")
I("ok the fourth bead in from the left", pick(O("bead"), af=[("leftmost", 4)]),
  scene=S(*row("bead", 5, dy=-0.05, size=BEAD), cam=False), out=["bead_4"],
  note="bare phrase = pick; 'in from the left' = from the left; robot frame only: from +y bead_1 .. bead_4")

sec(H, "ordinal", "electronics-repair")
I("ok um grab the third screw from the right", pick(O("screw"), af=[("rightmost", 3)]),
  scene=S(*row("screw", 4, dy=-0.06, size=SCREW), cam=False), out=["screw_2"],
  note="robot frame only (no camera); from the robot's right (-y): screw_4, screw_3, screw_2")
I("the last board on the right", pick(O("circuit board"), af=["rightmost"]),
  scene=S(*row("circuit board", 3, dy=-0.2, size=BOARD)), out=["defer"],
  note="bare phrase = pick; 'the last X on the right' = rightmost; no cue with the camera across: robot "
       "says circuit-board_3, the camera circuit-board_1 -> frame-ambiguous")

sec(H, "ordinal", "bakery")
I("take the first loaf on the left off the rack", pick(O("loaf"), on(O("rack")), af=["leftmost"]),
  scene=S(o("rack_1", 0.5, 0.0, size=(0.3, 0.7, 0.04)),
          *row("bread", 3, y0=0.2, dy=-0.2, size=LOAF, z=0.085), cam=False), out=["bread_1"],
  note="loaf = bread (lexicon); three loaves on the rack, robot frame only; leftmost = +y = bread_1")
I("pull the second tin from the back will you", pick(O("tin"), af=[("backmost", 2)]),
  scene=S(*col("tin", 4, x0=0.3, dx=0.16, size=(0.13, 0.24, 0.08)), cam=False), out=["tin_3"],
  note="back = far from the robot (large x): tin_4, tin_3; 'will you' is politeness")

sec(H, "ordinal", "florist")
I("I want the fourth bucket from the left, from where I'm standing",
  pick(O("bucket"), af=[("leftmost", 4)], cue="user"),
  scene=S(*row("bucket", 5, y0=0.5, dy=-0.25, size=BUCKET), user=True), out=["bucket_2"],
  note="'from where I'm standing' = user cue; the user across the table: their left = -y, so from -y: "
       "bucket_5, _4, _3, _2")

sec(H, "ordinal", "pet-shop")
I("can you get me the second bowl from the front", pick(O("bowl"), af=[("frontmost", 2)]),
  scene=S(*col("bowl", 4, x0=0.3, dx=0.17, size=PBOWL), cam=False), out=["bowl_2"],
  note="question = the command; robot front = small x: bowl_1, bowl_2")

sec(H, "ordinal", "blind-user")
I("give me the jar that's second from my right", pick(O("jar"), af=[("rightmost", 2)], cue="user"),
  scene=S(*row("jar", 4, dy=-0.18, size=JAR), user=True), out=["jar_2"],
  note="user across: their right = +y: jar_1, jar_2")

sec(H, "ordinal", "jeweller")
I("hand me the 3rd bead from the right", pick(O("bead"), af=[("rightmost", 3)]),
  scene=S(*row("bead", 4, dy=-0.05, size=BEAD), cam=False), out=["bead_2"],
  note="digit ordinal; robot frame only: from -y bead_4, bead_3, bead_2")

# --------------------------------------------------------------- superlatives
sec(H, "superlative", "jeweller")
I("can I have the littlest of the beads", pick(O("bead"), af=["smallest"]),
  scene=S(o("bead_1", 0.5, 0.15, size=(0.012, 0.012, 0.012)), o("bead_2", 0.5, 0.05, size=(0.02, 0.02, 0.02)),
          o("bead_3", 0.5, -0.05, size=(0.016, 0.016, 0.016))), out=["bead_1"],
  note="'littlest' = smallest (README); 'of the beads' adds no count; size superlatives are frame-free")
I("second biggest ring, the one for the display", pick(O("ring"), af=[("largest", 2)], un=["display"]),
  scene=S(o("ring_1", 0.5, 0.15, size=(0.02, 0.02, 0.008)), o("ring_2", 0.5, 0.05, size=(0.03, 0.03, 0.01)),
          o("ring_3", 0.5, -0.05, size=(0.025, 0.025, 0.009))), out=["defer"],
  note="purpose aside 'the one for the display' is reported from its first content word: unparsed -> defer")

sec(H, "superlative", "florist")
I("hand me the tallest of those vases", pick(O("vase"), af=["tallest"]),
  scene=S(o("vase_1", 0.55, 0.25, size=(0.12, 0.12, 0.25)), o("vase_2", 0.55, 0.0, size=(0.1, 0.1, 0.4)),
          o("vase_3", 0.55, -0.25, size=(0.14, 0.14, 0.3))), out=["vase_2"], note="tallest = greatest height")

sec(H, "superlative", "bakery")
I("biggest loaf goes on the cooling rack", put(O("loaf"), on(O("cooling rack")), af=["largest"]),
  scene=S(o("bread_1", 0.4, 0.3, size=(0.2, 0.1, 0.08)), o("bread_2", 0.4, 0.05, size=(0.28, 0.13, 0.11)),
          o("bread_3", 0.4, -0.2, size=(0.22, 0.11, 0.09)),
          o("cooling-rack_1", 0.7, 0.0, size=(0.3, 0.45, 0.03), receptacle=True)),
  out=["bread_2", "cooling-rack_1"], note="'X goes on Y' = put; loaf = bread; bread_2 has the largest box")

sec(H, "superlative", "pet-shop")
I("get the biggest chew toy down for me", pick(O("chew toy"), af=["largest"]),
  scene=S(o("chew-toy_1", 0.45, 0.2, size=(0.06, 0.06, 0.05)), o("chew-toy_2", 0.45, 0.0, size=(0.12, 0.06, 0.06)),
          o("chew-toy_3", 0.45, -0.2, size=(0.09, 0.05, 0.05))), out=["chew-toy_2"],
  note="'get X down for me' = pick; chew toy is a compound name")

sec(H, "superlative", "electronics-repair")
I("I need the smallest screwdriver off the mat", pick(O("screwdriver"), on(O("mat")), af=["smallest"]),
  scene=S(o("mat_1", 0.5, 0.0, size=(0.4, 0.5, 0.005)),
          o("screwdriver_1", 0.5, 0.15, size=(0.15, 0.025, 0.025), z=0.0175),
          o("screwdriver_2", 0.5, 0.0, size=(0.2, 0.03, 0.03), z=0.02),
          o("screwdriver_3", 0.5, -0.15, size=(0.1, 0.02, 0.02), z=0.015)), out=["screwdriver_3"],
  note="'I need X off Y' = pick X (on Y); all three lie on the mat; screwdriver_3 has the smallest box")

sec(H, "superlative", "blind-user")
I("hand me the bigger of the two mugs", pick(O("mug"), af=["largest"]),
  scene=S(o("mug_1", 0.5, 0.15, size=(0.08, 0.08, 0.09)), o("mug_2", 0.5, -0.15, size=(0.11, 0.11, 0.12)), user=True),
  out=["mug_2"], note="'the bigger of the two' = largest (query.py); 'of the two' adds no count")

sec(H, "superlative", "blind-user")
I("pass me the cup nearest me", pick(O("cup"), af=["frontmost"], cue="user"),
  scene=S(o("cup_1", 0.35, 0.1, size=(0.08, 0.08, 0.1)), o("cup_2", 0.7, -0.1, size=(0.08, 0.08, 0.1)), user=True),
  out=["cup_2"], note="'nearest me' = frontmost + user cue; the user stands across the table (x 1.3): cup_2")

# --------------------------------------------------------------- middle
sec(H, "middle", "florist")
I("just the middle bucket thanks", pick(O("bucket"), af=["middle"]),
  scene=S(*row("bucket", 3, y0=0.3, dy=-0.3, size=BUCKET)), out=["bucket_2"],
  note="bare phrase = pick; the middle of three is the same in the robot and the camera frame")

sec(H, "middle", "bakery")
I("grab the tin in the middle of the three", pick(O("tin"), af=["middle"]),
  scene=S(*row("tin", 3, dy=-0.2, size=TIN)), out=["tin_2"],
  note="'in the middle' = middle; the middle of three is the same in every frame")

sec(H, "middle", "pet-shop")
I("put the ball in the middle bowl", put(O("ball"), in_(O("bowl")), daf=["middle"]),
  scene=S(*row("bowl", 3, x=0.6, dy=-0.22, size=PBOWL), o("ball_1", 0.35, 0.0, size=(0.06, 0.06, 0.06))),
  out=["ball_1", "bowl_2"], note="anchor-free on the place qualifies its destination; the middle of three")

sec(H, "middle", "blind-user")
I("the one in the middle please", pick(O("object"), af=["middle"]),
  scene=S(o("mug_1", 0.5, 0.25, size=(0.09, 0.09, 0.1)), o("jar_1", 0.5, 0.0, size=JAR),
          o("tin_1", 0.5, -0.25, size=(0.1, 0.1, 0.08)), user=True), out=["jar_1"],
  note="no noun: category object; middle of the three objects in a row, frame-free for an odd row")

# --------------------------------------------------------------- negation
sec(H, "negation", "jeweller")
I("the ring that's not on the tray", pick(O("ring"), on(O("tray"), neg=True)),
  scene=S(o("tray_1", 0.5, 0.15, size=(0.15, 0.1, 0.015)),
          o("ring_1", 0.5, 0.15, size=RING, z=0.02), o("ring_2", 0.5, -0.15, size=RING)), out=["ring_2"],
  note="ring_1 sits on the tray (bottom 0.015 = tray top), ring_2 on the bench")

sec(H, "negation", "electronics-repair")
I("pick up the screw that isnt in the parts bin", pick(O("screw"), in_(O("parts bin"), neg=True)),
  scene=S(o("parts-bin_1", 0.55, 0.2, size=(0.15, 0.1, 0.06), receptacle=True),
          o("screw_1", 0.55, 0.2, size=SCREW, z=0.01), o("screw_2", 0.45, -0.15, size=SCREW)),
  out=["screw_2"], note="'isnt' = isn't; screw_1 lies inside the bin")

sec(H, "negation", "florist")
I("not the red rose, the other one", pick(O("rose", ex=[O("rose", "red")])),
  scene=S(o("rose_1", 0.45, 0.15, "red", size=STEM), o("rose_2", 0.45, -0.1, "white", size=STEM)),
  out=["rose_2"], note="README: one phrase, the exclude entry keeps its noun ({rose, red}); the contrast word 'other' adds no other flag")

sec(H, "negation", "bakery")
I("hand me the loaf that's not sitting on the board", pick(O("loaf"), on(O("board"), neg=True)),
  scene=S(o("board_1", 0.5, 0.2, size=(0.35, 0.25, 0.02)), o("bread_1", 0.5, 0.2, size=LOAF, z=0.065),
          o("bread_2", 0.5, -0.2, size=LOAF)), out=["bread_2"],
  note="'sitting on' = on; bread_1 rests on the board")

sec(H, "negation", "pet-shop")
I("give me the toy that's not in the cage", pick(O("toy"), in_(O("cage"), neg=True)),
  scene=S(o("cage_1", 0.6, 0.2, size=(0.4, 0.3, 0.25), receptacle=True),
          o("toy_1", 0.6, 0.2, size=TOY, z=0.04), o("toy_2", 0.4, -0.25, size=TOY)), out=["toy_2"],
  note="toy_1 is inside the cage's box; toy_2 on the counter")
I("the bowl thats not next to the cage", pick(O("bowl"), nxt(O("cage"), neg=True)),
  scene=S(o("cage_1", 0.6, 0.2, size=(0.4, 0.3, 0.25), receptacle=True),
          o("bowl_1", 0.6, -0.03, size=PBOWL), o("bowl_2", 0.4, -0.4, size=PBOWL)), out=["bowl_2"],
  note="bowl_1 stands 0.5 cm from the cage's side, bowl_2 about 40 cm away: the contrast is clear")

sec(H, "negation", "blind-user")
I("not the cold one, the other mug", pick(O("mug"), un=["cold"]),
  scene=S(o("mug_1", 0.5, 0.15, size=(0.09, 0.09, 0.1)), o("mug_2", 0.5, -0.15, size=(0.09, 0.09, 0.1)), user=True),
  out=["defer"], note="'cold' (touch) has no attribute key: a negated unsupported modifier reports the modifier only")

# --------------------------------------------------------------- exclusion
sec(H, "exclusion", "electronics-repair")
I("all the screws except the black one go in the bin",
  pick(O("screw", n="all", ex=[X("black")])), place(HELD, in_(O("bin"))),
  scene=S(o("screw_1", 0.4, 0.2, "silver", size=SCREW), o("screw_2", 0.4, 0.05, "silver", size=SCREW),
          o("screw_3", 0.4, -0.1, "black", size=SCREW), o("bin_1", 0.65, -0.2, size=(0.15, 0.12, 0.07))),
  out=[["screw_1", "screw_2"], "bin_1", ["screw_1", "screw_2"], "bin_1"],
  note="'X go in Y' = put; bare plural = all, minus the black one; one pick/place pair per member")

sec(H, "exclusion", "jeweller")
I("any bead except the glass ones", pick(O("bead", ex=[X(m="glass")])),
  scene=S(o("bead_1", 0.5, 0.1, material="glass", size=BEAD), o("bead_2", 0.5, 0.0, material="glass", size=BEAD),
          o("bead_3", 0.5, -0.1, material="wood", size=BEAD)), out=["bead_3"],
  note="'any' keeps one pick (no count); one bead is left after the exclusion")

sec(H, "exclusion", "florist")
I("put all the tulips in the bucket apart from the yellow ones",
  pick(O("tulip", n="all", ex=[X("yellow")])), place(HELD, in_(O("bucket"))),
  scene=S(o("tulip_1", 0.4, 0.25, "pink", size=STEM), o("tulip_2", 0.4, 0.15, "yellow", size=STEM),
          o("tulip_3", 0.4, 0.05, "pink", size=STEM), o("bucket_1", 0.6, -0.3, size=BUCKET)),
  out=[["tulip_1", "tulip_3"], "bucket_1", ["tulip_1", "tulip_3"], "bucket_1"],
  note="the exclusion after the destination still restricts the tulips")

sec(H, "exclusion", "bakery")
I("move every loaf except the burnt one onto the tray", pick(O("loaf", n="all"), un=["burnt"]),
  place(HELD, on(O("tray"))),
  scene=S(*row("bread", 3, x=0.35, y0=0.3, dy=-0.2, size=LOAF), o("tray_1", 0.7, 0.0, size=(0.35, 0.45, 0.02))),
  out=["defer"], note="'burnt' has no attribute key: the negated modifier is reported (modifier only) -> defer")

sec(H, "exclusion", "pet-shop")
I("give me any ball other than the blue one", pick(O("ball", ex=[X("blue")])),
  scene=S(o("ball_1", 0.45, 0.15, "blue", size=(0.06, 0.06, 0.06)), o("ball_2", 0.45, -0.15, "red", size=(0.06, 0.06, 0.06))),
  out=["ball_2"], note="'other than' = except; no other flag")

# --------------------------------------------------------------- other
sec(H, "other", "jeweller")
I("put the gold ring on the tray and the other ring in the pouch",
  put(O("ring", c="gold"), on(O("tray"))), put(O("ring", other=True), in_(O("pouch"))),
  scene=S(o("ring_1", 0.4, 0.1, "gold", size=RING), o("ring_2", 0.4, -0.1, "silver", size=RING),
          o("tray_1", 0.65, 0.2, size=(0.15, 0.1, 0.015)), o("pouch_1", 0.65, -0.2, size=(0.1, 0.08, 0.03))),
  out=["ring_1", "tray_1", "ring_2", "pouch_1"], note="'the other ring' = not the earlier primitive's ring")

sec(H, "other", "florist")
I("move the white rose to the tall vase and the other rose into the bucket",
  put(O("rose", c="white"), in_(O("vase", s="large"))), put(O("rose", other=True), in_(O("bucket"))),
  scene=S(o("rose_1", 0.35, 0.2, "white", size=STEM), o("rose_2", 0.35, -0.05, "red", size=STEM),
          o("vase_1", 0.7, 0.3, size=(0.12, 0.12, 0.4), size_attr="large"),
          o("vase_2", 0.7, 0.05, size=(0.12, 0.12, 0.2), size_attr="small"), o("bucket_1", 0.7, -0.3, size=BUCKET)),
  out=["rose_1", "vase_1", "rose_2", "bucket_1"],
  note="'tall' = large (lexicon); 'to Y' with a container = in; a lying stem's smaller side fits the vase")

sec(H, "other", "bakery")
I("put the brown loaf in the bag and the other loaf on the rack",
  put(O("loaf", c="brown"), in_(O("bag"))), put(O("loaf", other=True), on(O("rack"))),
  scene=S(o("bread_1", 0.35, 0.2, "brown", size=LOAF), o("bread_2", 0.35, -0.1, "white", size=LOAF),
          o("bag_1", 0.7, 0.25, size=(0.3, 0.18, 0.05)), o("rack_1", 0.7, -0.2, size=(0.3, 0.3, 0.04))),
  out=["bread_1", "bag_1", "bread_2", "rack_1"], note="the bag (0.18) holds the loaf's 0.11 side")

sec(H, "other", "pet-shop")
I("red ball goes in the basket, and the other ball back in the cage",
  put(O("ball", c="red"), in_(O("basket"))), put(O("ball", other=True), in_(O("cage"))),
  scene=S(o("ball_1", 0.35, 0.1, "red", size=(0.06, 0.06, 0.06)), o("ball_2", 0.35, -0.1, "green", size=(0.06, 0.06, 0.06)),
          o("basket_1", 0.7, 0.3), o("cage_1", 0.65, -0.25, size=(0.35, 0.3, 0.25), receptacle=True)),
  out=["ball_1", "basket_1", "ball_2", "cage_1"],
  note="'X goes in Y' = put; the second clause shares the verb; 'back' (return) is consumed")

# --------------------------------------------------------------- corrections
sec(H, "correction", "jeweller")
I("the silver ring, no sorry, the gold one", pick(O("ring", c="gold")),
  scene=S(o("ring_1", 0.5, 0.1, "silver", size=RING), o("ring_2", 0.5, -0.1, "gold", size=RING)),
  out=["ring_2"], note="the later phrase replaces the retracted one; 'one' takes the noun ring")

sec(H, "correction", "electronics-repair")
I("grab the red wire - er I mean the black one", pick(O("wire", c="black")),
  scene=S(o("wire_1", 0.5, 0.15, "red", size=(0.2, 0.01, 0.01)), o("wire_2", 0.5, -0.15, "black", size=(0.2, 0.01, 0.01))),
  out=["wire_2"], note="'er I mean' marks the self-correction")

sec(H, "correction", "florist")
I("put the tulip in the blue bucket, wait, the green bucket", put(O("tulip"), in_(O("bucket", c="green"))),
  scene=S(o("tulip_1", 0.35, 0.0, "yellow", size=STEM), o("bucket_1", 0.65, 0.25, "blue", size=BUCKET),
          o("bucket_2", 0.65, -0.25, "green", size=BUCKET)), out=["tulip_1", "bucket_2"],
  note="the correction replaces the destination only")

sec(H, "correction", "bakery")
I("take the wholemeal, actually no, the white loaf", pick(O("loaf", c="white")),
  scene=S(o("bread_1", 0.45, 0.2, "brown", size=LOAF), o("bread_2", 0.45, -0.2, "white", size=LOAF)),
  out=["bread_2"], note="'actually no' retracts 'the wholemeal' (neither represented nor reported)")

sec(H, "correction", "pet-shop")
I("pass me the leash, sorry, the collar", pick(O("collar")),
  scene=S(o("leash_1", 0.45, 0.2, size=(0.15, 0.1, 0.03)), o("collar_1", 0.45, -0.2, size=(0.1, 0.1, 0.02))),
  out=["collar_1"], note="'sorry' + a new phrase = correction")

sec(H, "correction", "blind-user")
I("the one on my left, no, on my right", pick(O("object"), af=["rightmost"], cue="user"),
  scene=S(o("jar_1", 0.5, 0.2, size=JAR), o("tin_1", 0.5, -0.2, size=(0.1, 0.1, 0.08)), user=True),
  out=["jar_1"], note="the corrected side replaces 'on my left'; user across: their right = +y = jar_1")

# --------------------------------------------------------------- comparatives
sec(H, "comparative", "florist")
I("grab a vase that's taller than the jug", pick(O("vase"), A("taller_than", O("jug"))),
  scene=S(o("jug_1", 0.5, 0.3, size=(0.12, 0.12, 0.22)), o("vase_1", 0.5, 0.05, size=(0.1, 0.1, 0.15)),
          o("vase_2", 0.5, -0.2, size=(0.12, 0.12, 0.35))), out=["vase_2"],
  note="only vase_2 (0.35 m) is taller than the jug (0.22 m)")

sec(H, "comparative", "pet-shop")
I("grab the bowl that's bigger than the green one", pick(O("bowl"), A("larger_than", O("bowl", c="green"))),
  scene=S(o("bowl_1", 0.5, 0.3, "green", size=(0.14, 0.14, 0.06)), o("bowl_2", 0.5, 0.05, "red", size=(0.1, 0.1, 0.04)),
          o("bowl_3", 0.5, -0.25, "blue", size=(0.2, 0.2, 0.08))), out=["bowl_3"],
  note="'the green one' = the green bowl as anchor; bowl_3 is the only larger one")

sec(H, "comparative", "bakery")
I("any loaf thats taller than the baguette", pick(O("loaf"), A("taller_than", O("baguette"))),
  scene=S(o("baguette_1", 0.4, 0.3, size=(0.6, 0.07, 0.07)), o("bread_1", 0.55, 0.0, size=(0.22, 0.12, 0.12)),
          o("bread_2", 0.55, -0.25, size=(0.2, 0.1, 0.05))), out=["bread_1"],
  note="'any' keeps one pick; only bread_1 (12 cm high) is taller than the baguette (7 cm); 'thats' = that's")

sec(H, "comparative", "electronics-repair")
I("the screwdriver that's smaller than the pliers", pick(O("screwdriver"), A("smaller_than", O("pliers"))),
  scene=S(o("pliers_1", 0.5, 0.3, size=(0.16, 0.05, 0.02)), o("screwdriver_1", 0.5, 0.05, size=(0.22, 0.03, 0.03)),
          o("screwdriver_2", 0.5, -0.2, size=(0.1, 0.02, 0.02))), out=["screwdriver_2"],
  note="pliers: one object (pluralia tantum); volumes 1.6e-4 vs 2.0e-4 (bigger) and 0.4e-4 (smaller)")
