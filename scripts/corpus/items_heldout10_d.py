"""heldout10, part D (author F17, ids 101-199 of each class): the untouched second fresh split
written late in session 6. Parts D-F together cover every class of data/corpus/README.md plus
``correction``, weighted toward crowd referring descriptions and benchmark task language.

Voices new to the corpus: part D ``crowd-7`` (crowd-written referring descriptions of one
object among look-alikes on a table, written for someone else: relations, ordinals, colours,
"the one that ...", slips and run-ons); part E ``benchmark-paraphrase-9`` (manipulation-benchmark
task language reworded by hand, and human paraphrases of it); part F ``non-native-6`` (a
learner's English with L1 transfer: article drops, word order, preposition and plural slips)
and ``night-shift`` (a tired worker at the end of a long shift: flat, clipped, sometimes wrong
then corrected).

Written by hand from the program schema (``language/query.py``), data/corpus/README.md's
conventions and the call format of kit.py / build.py only: no parser, grounder or bench was
run on these items; no parser source, parser test, corpus jsonl or other items file's
sentences or scenes were read. Scene frames as in kit.py: robot left = +y, front = nearer the
robot (small x); the standard external camera stands across the table (its left = -y, its
front = large x). With no cue a directional word is read in every frame the scene offers, so a
scene meant to execute one has no camera (``cam=False``); a scene with the camera whose frames
disagree defers. A human-view cue ("my left") with no posed user reads in the external camera.
Every object that receives a place is a receptacle (``receptacle=True`` written out) and fits
by docs/grounding.md's rule. A scene with a table region holds ``table_1`` (top at z = 0).
Any primitive with an unparsed span defers.

Conventions applied in parts D-F beyond data/corpus/README.md (each consistent with it):

- Crowd descriptions with no verb are a pick; a trailing "the X one" restating the head adds
  its modifiers to the one phrase; a leading or inner "its" is framing, consumed ("out of the
  four jars its the one third from the front"). "of the mugs, the one ..." / "the grey one of
  the phones" supply the category of "one". "whichever X isnt the <colour> one" = exclude that
  colour. A colour or feature of a part ("with orange handles", "green on top", "with the flip
  lid") is reported, also when negated.
- A benchmark's object name with an underscore or CamelCase is read as its words
  ("soda_can" = ``soda can``, "SaltShaker" = ``salt shaker``); names stay whole as said
  ("wire basket", "salad dressing bottle", "orange juice carton"); "the top drawer of the
  cabinet", "the left compartment of the utensil caddy", "the back burner" are parts
  (``part`` as said, ``part_of`` only when the parent is named); "the front right area of the
  table" is a table region. "push", "open", "stir", "unplug", "flip", "turn on", "switch off"
  are unsupported (error alone, top-level span after a supported put that does not depend on
  them). "leave X next to Y" with a destination = put.
- Learner forms (non-native-6): "please you take", "I want that you", "can you to", "if is
  possible, you put" are request frames; "after" between two verbs = then; "more near to you"
  = nearest you (frontmost, robot cue); "on the left side from Y" = left_of Y; "near of" =
  near; "the all forks" = all the forks; "in middle of three" = the middle one (no count);
  "give" / "you take" at the end of an object-first sentence is the pick; "from on the book" =
  a source on the book.
- Night-shift: "scratch that" and "nah" mark a self-correction like "sorry" / "no"; "ugh.",
  "whatever.", "last one.", "yeah", "just" are fillers; "X go(es) on / in Y" = put.
"""

from build import I, sec
from kit import *

H = "heldout10"


def table() -> dict:
    """The work surface (top at z = 0) for scenes with a table region."""
    return o("table_1", 0.5, 0.0, z=-0.01)


def R(oid: str, x: float, y: float, color: str | None = None, **kw) -> dict:
    """A receptacle (a place goes to it)."""
    return o(oid, x, y, color, receptacle=True, **kw)


def onto(oid: str, base: dict, color: str | None = None, dx: float = 0.0, dy: float = 0.0, **kw) -> dict:
    """An object resting on ``base`` (its centre over the base's footprint)."""
    cat = kw.pop("cat", None) or oid.rsplit("_", 1)[0].replace("-", " ")
    sz = kw.pop("size", None) or SIZES.get(cat, DEFAULT_SIZE)
    top = base["position"][2] + base["size"][2] / 2
    return o(oid, base["position"][0] + dx, base["position"][1] + dy, color, cat=cat, size=sz,
             z=round(top + sz[2] / 2, 4), **kw)


C = "crowd-7"

# ----------------------------------------------------------------------------- ordinal
sec(H, "ordinal", C, first=101)
I("second mug from the left, the white one",
  pick(O("mug", "white"), af=[("leftmost", 2)]),
  scene=S(*row("mug", 4, colors=["white", "white", "white", "red"]), cam=False), out=["mug_2"],
  note="three white mugs and a red one on the right; robot frame only; the second white one from the left is mug_2")
I("3rd bottle counting from the right side",
  pick(O("bottle"), af=[("rightmost", 3)]),
  scene=S(*row("bottle", 4, colors=["green", "green", "green", "green"]), cam=False), out=["bottle_2"],
  note="four green bottles; third from the right (robot frame) is bottle_2")
I("out of the four jars its the one third from the front",
  pick(O("jar"), af=[("frontmost", 3)]),
  scene=S(*col("jar", 4, x0=0.3, dx=0.13), cam=False), out=["jar_3"],
  note="'out of the four' restates the set (no count), 'its' is framing; column of jars, third nearest the robot")
I("the last blue cup on the right",
  pick(O("cup", "blue"), af=["rightmost"]),
  scene=S(*row("cup", 3, colors=["blue", "blue", "blue"]), cam=False), out=["cup_3"],
  note="'the last X on the right' = rightmost; three blue cups, robot frame only")
I("the 2nd candle from the left but counting from where I sit",
  pick(O("candle"), af=[("leftmost", 2)], cue="user"),
  scene=S(*row("candle", 3, colors=["white", "white", "white"], size=(0.05, 0.05, 0.12))), out=["candle_2"],
  note="user cue, no posed user: the external camera's frame; candle_3 is its leftmost, candle_2 the second (the middle one either way)")

# ----------------------------------------------------------------------------- superlative
sec(H, "superlative", C, first=101)
I("the biggest bowl, the orange-ish one",
  pick(O("bowl", "orange"), af=["largest"]),
  scene=S(o("bowl_1", 0.5, 0.3, "orange", size=(0.2, 0.2, 0.08)), o("bowl_2", 0.5, 0.0, "orange"),
          o("bowl_3", 0.5, -0.3, "blue", size=(0.16, 0.16, 0.07)), cam=False), out=["bowl_1"],
  note="hedged colour 'orange-ish' = orange; of the two orange bowls bowl_1 is larger (and largest overall)")
I("smallest teddy bear",
  pick(O("teddy bear"), af=["smallest"]),
  scene=S(o("teddy-bear_1", 0.5, 0.3, "brown", cat="teddy bear", size=(0.16, 0.12, 0.2)),
          o("teddy-bear_2", 0.5, 0.0, "brown", cat="teddy bear", size=(0.08, 0.06, 0.1)),
          o("teddy-bear_3", 0.5, -0.3, "brown", cat="teddy bear", size=(0.12, 0.09, 0.15)), cam=False),
  out=["teddy-bear_2"], note="three brown teddy bears, teddy-bear_2 is clearly the smallest")
I("tallest of the three vases, the blue glass one",
  pick(O("vase", "blue", m="glass"), af=["tallest"]),
  scene=S(o("vase_1", 0.5, 0.3, "blue", size=(0.1, 0.1, 0.3), material="glass"),
          o("vase_2", 0.5, 0.0, "blue", size=(0.1, 0.1, 0.18), material="glass"),
          o("vase_3", 0.5, -0.3, "blue", size=(0.1, 0.1, 0.22), material="glass"), cam=False),
  out=["vase_1"], note="'of the three' restates the set (no count); vase_1 is the tallest")
I("of the mugs, the one that's furthest from the kettle",
  pick(O("mug"), farthest(O("kettle"))),
  scene=S(o("kettle_1", 0.45, 0.35), o("mug_1", 0.45, 0.2, "gray"), o("mug_2", 0.6, 0.0, "gray"),
          o("mug_3", 0.5, -0.35, "gray"), cam=False), out=["mug_3"],
  note="'of the mugs' ('of the mugs' supplies the category of 'the one'); mug_3 is farthest from the kettle")

# ----------------------------------------------------------------------------- middle
sec(H, "middle", C, first=101)
I("the glass in the middle",
  pick(O("glass"), af=["middle"]),
  scene=S(*row("glass", 3, y0=0.25, dy=-0.25), cam=False), out=["glass_2"],
  note="three glasses in a row; the middle one is glass_2 in any frame")
I("center plate",
  pick(O("plate"), af=["center"]),
  scene=S(o("plate_1", 0.5, 0.35, "white"), o("plate_2", 0.5, 0.0, "white"), o("plate_3", 0.5, -0.35, "white"),
          cam=False), out=["plate_2"],
  note="'the center X' = center; plate_2 sits in the middle of the table")
I("the middle one of the 3 remotes",
  pick(O("remote"), af=["middle"]),
  scene=S(*row("remote", 3, colors=["black", "black", "black"]), cam=False), out=["remote_2"],
  note="'of the 3 remotes' restates the set, no count; remote_2 is between the other two")
I("middle sponge, its yellow with green on top",
  pick(O("sponge", "yellow"), af=["middle"], un=["green on top"]),
  scene=S(*row("sponge", 3, colors=["yellow", "yellow", "yellow"]), cam=False), out=["defer"],
  note="'green on top' describes a part's colour the program cannot carry: reported, so the pick defers")

# ----------------------------------------------------------------------------- negation
sec(H, "negation", C, first=101)
I("not the green apple, the other apple",
  pick(O("apple", ex=[O("apple", "green")])),
  scene=S(o("apple_1", 0.5, 0.2, "green"), o("apple_2", 0.5, -0.2, "red"), cam=False), out=["apple_2"],
  note="negation with a contrast 'other' in the same request: exclude {apple, green}, no other flag; the red apple")
I("the mug that isnt next to the laptop",
  pick(O("mug"), nxt(O("laptop"), neg=True)),
  scene=S(o("laptop_1", 0.5, 0.3, "gray", size=(0.3, 0.22, 0.02)), o("mug_1", 0.5, 0.12, "white"),
          o("mug_2", 0.5, -0.3, "white"), cam=False), out=["mug_2"],
  note="negated next_to: mug_1 sits beside the laptop, mug_2 is far from it")
I("the can which is not on the tray",
  pick(O("can"), on(O("tray"), neg=True)),
  scene=S(tr := o("tray_1", 0.5, 0.25), onto("can_1", tr, "red"), o("can_2", 0.5, -0.25, "red"), cam=False),
  out=["can_2"], note="can_1 stands on the tray; the one not on it is can_2")
I("scissors, not the ones with orange handles",
  pick(O("scissors"), un=["orange handles"]),
  scene=S(o("scissors_1", 0.5, 0.2, "orange"), o("scissors_2", 0.5, -0.2, "black"), cam=False), out=["defer"],
  note="the handles' colour describes a part: reported (negated modifier keeps its span), so the pick defers")

# ----------------------------------------------------------------------------- exclusion
sec(H, "exclusion", C, first=101)
I("whichever marker isnt the red one",
  pick(O("marker", ex=[X("red")])),
  scene=S(o("marker_1", 0.5, 0.2, "red"), o("marker_2", 0.5, -0.2, "black"), cam=False), out=["marker_2"],
  note="'the X thats not <colour>' = exclude that colour; one marker is left")
I("every block but the blue",
  pick(O("block", ex=[X("blue")], n="all")),
  scene=S(*row("block", 3, colors=["blue", "green", "yellow"]), cam=False), out=[["block_2", "block_3"], "defer"],
  note="count all minus the blue one; a plural pick with no place: the first member, then defer (one gripper)")
I("the spoon, anything but the wooden one",
  pick(O("spoon", ex=[X(m="wood")])),
  scene=S(o("spoon_1", 0.5, 0.2, material="wood"), o("spoon_2", 0.5, -0.2, "silver", material="metal"),
          cam=False), out=["spoon_2"],
  note="exclude the wooden spoon; the metal one is left")

# ----------------------------------------------------------------------------- other
sec(H, "other", C, first=101)
I("the other pen please",
  pick(O("pen", other=True)),
  scene=S(o("pen_1", 0.5, 0.2, "blue"), o("pen_2", 0.5, -0.2, "blue"), cam=False), out=["defer"],
  note="'the other X' with no earlier primitive sets other: nothing to contrast with, defer")
I("grab the lemon, and then the other lemon",
  pick(O("lemon")), pick(O("lemon", other=True)),
  scene=S(o("lemon_1", 0.5, 0.2), o("lemon_2", 0.5, -0.2), cam=False), out=["defer"],
  note="two identical lemons: the first pick is ambiguous, so it defers")

# ----------------------------------------------------------------------------- relation
sec(H, "relation", C, first=101)
I("the bowl right behind the toaster",
  pick(O("bowl"), behind(O("toaster"))),
  scene=S(o("toaster_1", 0.4, 0.15, "silver", size=(0.25, 0.15, 0.18)), o("bowl_1", 0.62, 0.15, "white"),
          o("bowl_2", 0.45, -0.3, "white"), cam=False), out=["bowl_1"],
  note="robot frame: behind = farther from the robot (larger x); bowl_1 is right behind the toaster")
I("its the banana beside the cutting board",
  pick(O("banana"), nxt(O("cutting board"))),
  scene=S(o("cutting-board_1", 0.5, 0.25, "brown", cat="cutting board", size=(0.3, 0.2, 0.02)),
          o("banana_1", 0.5, 0.04), o("banana_2", 0.5, -0.35), cam=False), out=["banana_1"],
  note="'its' framing; 'beside' = next_to; banana_1 lies beside the board")
I("the apple that is between the two mugs",
  pick(O("apple"), *between(O("mug"), O("mug"))),
  scene=S(o("mug_1", 0.5, 0.25, "white"), o("apple_1", 0.5, 0.1), o("mug_2", 0.5, -0.05, "white"),
          o("apple_2", 0.5, -0.35), cam=False), out=["apple_1"],
  note="apple_1 sits between the mugs, apple_2 outside them")
I("the cup closest to the sink",
  pick(O("cup"), closest(O("sink"))),
  scene=S(o("sink_1", 0.6, 0.3, size=(0.3, 0.25, 0.12)), o("cup_1", 0.4, 0.05, "white"), o("cup_2", 0.4, -0.3, "white"),
          cam=False), out=["cup_1"], note="cup_1 is nearer the sink than cup_2")
I("the knife in front of the plate, the one with a black handle",
  pick(O("knife"), front(O("plate")), un=["black handle"]),
  scene=S(o("plate_1", 0.55, 0.2, "white"), o("knife_1", 0.3, 0.2), o("knife_2", 0.5, -0.3), cam=False),
  out=["defer"], note="the handle's colour describes a part: reported, so the pick defers")

I("apple thats in the blue bowl",
  pick(O("apple"), in_(O("bowl", "blue"))),
  scene=S(o("bowl_1", 0.5, 0.25, "blue", size=(0.16, 0.16, 0.06)), o("apple_1", 0.5, 0.25, "red", z=0.04),
          o("bowl_2", 0.5, -0.2, "white", size=(0.16, 0.16, 0.06)), o("apple_2", 0.5, -0.2, "red", z=0.04), cam=False),
  out=["apple_1"], note="each bowl holds an apple; the one in the blue bowl is apple_1")
I("the remote sitting on the red book",
  pick(O("remote"), on(O("book", "red"))),
  scene=S(o("book_1", 0.5, 0.25, "red"), o("remote_1", 0.5, 0.25, "black", size=(0.15, 0.05, 0.02), z=0.04),
          o("book_2", 0.5, -0.2, "blue"), o("remote_2", 0.5, -0.2, "black", size=(0.15, 0.05, 0.02), z=0.04), cam=False),
  out=["remote_1"], note="'sitting on' = on; remote_1 rests on the red book, remote_2 on the blue one")
I("the spoon in the mug, the mug that is green",
  pick(O("spoon"), in_(O("mug", "green"))),
  scene=S(o("mug_1", 0.5, 0.25, "green"), o("spoon_1", 0.5, 0.25, "silver", size=(0.02, 0.02, 0.15), z=0.075),
          o("mug_2", 0.5, -0.2, "white"), o("spoon_2", 0.5, -0.2, "silver", size=(0.02, 0.02, 0.15), z=0.075), cam=False),
  out=["spoon_1"], note="the restated anchor head adds its colour to the one anchor phrase; spoon_1 stands in the green mug")
I("the glass thats not on a coaster",
  pick(O("glass"), on(O("coaster"), neg=True)),
  scene=S(o("coaster_1", 0.5, 0.25, "brown", size=(0.1, 0.1, 0.01), receptacle=True), o("glass_1", 0.5, 0.25, z=0.07),
          o("glass_2", 0.5, -0.2), cam=False),
  out=["glass_2"], note="glass_1 stands on the coaster; the one not on it is glass_2")

# ----------------------------------------------------------------------------- attribute
sec(H, "attribute", C, first=101)
I("small purple cup",
  pick(O("cup", "purple", "small")),
  scene=S(o("cup_1", 0.5, 0.3, "purple", size_attr="large", size=(0.1, 0.1, 0.14)),
          o("cup_2", 0.5, 0.0, "purple", size_attr="small", size=(0.06, 0.06, 0.07)),
          o("cup_3", 0.5, -0.3, "green", size_attr="small", size=(0.06, 0.06, 0.07)), cam=False), out=["cup_2"],
  note="the only cup both purple and small")
I("the plastic fork, not metal",
  pick(O("fork", m="plastic", ex=[X(m="metal")])),
  scene=S(o("fork_1", 0.5, 0.2, "white", material="plastic"), o("fork_2", 0.5, -0.2, "silver", material="metal"),
          cam=False), out=["fork_1"], note="material plastic, metal excluded: fork_1")
I("the grey one of the phones",
  pick(O("phone", "gray")),
  scene=S(o("phone_1", 0.5, 0.2, "gray", size=(0.08, 0.16, 0.01)), o("phone_2", 0.5, -0.2, "black", size=(0.08, 0.16, 0.01)),
          cam=False), out=["phone_1"], note="'grey' -> gray; 'of the phones' supplies the category")
I("the yellow tennis ball",
  pick(O("tennis ball", "yellow")),
  scene=S(o("tennis-ball_1", 0.5, 0.2, "yellow", cat="tennis ball", size=(0.07, 0.07, 0.07)),
          o("tennis-ball_2", 0.5, -0.2, "yellow", cat="tennis ball", size=(0.07, 0.07, 0.07)), cam=False),
  out=["defer"], note="two yellow tennis balls alike: ambiguous, defer")
I("big wooden spoon not the small one",
  pick(O("spoon", s="large", m="wood", ex=[X(s="small")])),
  scene=S(o("spoon_1", 0.5, 0.2, size=(0.3, 0.06, 0.03), material="wood", size_attr="large"),
          o("spoon_2", 0.5, -0.2, size=(0.14, 0.03, 0.02), material="wood", size_attr="small"), cam=False),
  out=["spoon_1"], note="large wooden spoon, the small one excluded: spoon_1")

# ----------------------------------------------------------------------------- comparative
sec(H, "comparative", C, first=101)
I("the box thats bigger than the shoebox",
  pick(O("box"), A("larger_than", O("shoebox"))),
  scene=S(o("shoebox_1", 0.5, 0.35, size=(0.3, 0.18, 0.12)), o("box_1", 0.5, 0.0, size=(0.4, 0.3, 0.2)),
          o("box_2", 0.5, -0.35, size=(0.1, 0.08, 0.08)), cam=False), out=["box_1"],
  note="box_1 is larger than the shoebox, box_2 smaller")
I("the bigger of the 2 pineapples",
  pick(O("pineapple"), af=["largest"]),
  scene=S(o("pineapple_1", 0.5, 0.2, size=(0.12, 0.12, 0.25)), o("pineapple_2", 0.5, -0.2, size=(0.09, 0.09, 0.17)),
          cam=False), out=["pineapple_1"], note="'the bigger of the two X' = largest; pineapple_1")
I("the candle thats shorter than the salt shaker",
  pick(O("candle"), A("shorter_than", O("salt shaker"))),
  scene=S(o("salt-shaker_1", 0.5, 0.35), o("candle_1", 0.5, 0.1, size=(0.05, 0.05, 0.2)),
          o("candle_2", 0.5, -0.2, size=(0.05, 0.05, 0.05)), cam=False), out=["candle_2"],
  note="the shaker is 9 cm tall; candle_2 (5 cm) is shorter, candle_1 (20 cm) is not")

# ----------------------------------------------------------------------------- cue-scope
sec(H, "cue-scope", C, first=101)
I("from the robots side its the left bottle",
  pick(O("bottle"), af=["leftmost"], cue="robot"),
  scene=S(*row("bottle", 3, colors=["brown", "brown", "brown"])), out=["bottle_1"],
  note="robot cue: leftmost in the robot frame is bottle_1 (the camera would say bottle_3)")
I("the pear on my right",
  pick(O("pear"), af=["rightmost"], cue="user"),
  scene=S(*row("pear", 3)), out=["pear_1"],
  note="user cue, no posed user: the external camera frame, whose right is the robot's left: pear_1")
I("rightmost mug in the picture",
  pick(O("mug"), af=["rightmost"], cue="camera"),
  scene=S(*row("mug", 3, colors=["white", "white", "white"])), out=["mug_1"],
  note="a side with 'in the picture' sets the camera cue; the camera's right is +y: mug_1")

# ----------------------------------------------------------------------------- frame-conflict
sec(H, "frame-conflict", C, first=101)
I("the box on the left, like my left and the robots left both",
  pick(O("box"), af=["leftmost"], conflict=("user", "robot")),
  scene=S(*row("box", 3, dy=-0.22)), out=["defer"],
  note="one side word said for two viewers, not a correction: frame conflict, defer")
I("the cup on the left, your left not mine",
  pick(O("cup"), af=["leftmost"], cue="robot"), cls="correction",
  scene=S(*row("cup", 3, colors=["red", "red", "red"])), out=["cup_1"],
  note="the frame corrected in passing: only the robot cue holds; leftmost in the robot frame is cup_1")

# ----------------------------------------------------------------------------- typo
sec(H, "typo", C, first=101)
I("the secnod bowl from the rigth",
  pick(O("bowl"), af=[("rightmost", 2)]),
  scene=S(*row("bowl", 3, colors=["white", "white", "white"]), cam=False), out=["bowl_2"],
  note="typos corrected: second, right; bowl_2 is second from the right")
I("the yelow bananna",
  pick(O("banana", "yellow")),
  scene=S(o("banana_1", 0.5, 0.2, "yellow"), o("banana_2", 0.5, -0.2, "green"), cam=False), out=["banana_1"],
  note="yellow, banana corrected; only banana_1 is yellow")
I("the glas closest too the jug",
  pick(O("glass"), closest(O("jug"))),
  scene=S(o("jug_1", 0.5, 0.3, size=(0.12, 0.12, 0.22)), o("glass_1", 0.5, 0.15), o("glass_2", 0.5, -0.3), cam=False),
  out=["glass_1"], note="glass, to corrected; glass_1 is next to the jug")

# ----------------------------------------------------------------------------- unparsed
sec(H, "unparsed", C, first=101)
I("the mug with the chip on the rim",
  pick(O("mug"), un=["chip on the rim"]),
  scene=S(*row("mug", 2, colors=["white", "white"]), cam=False), out=["defer"],
  note="damage on a part has no slot: reported, defer")
I("the shiny red apple, the one that looks like it was just washed",
  pick(O("apple", "red"), un=["shiny", "looks like it was just washed"]),
  scene=S(o("apple_1", 0.5, 0.2, "red"), o("apple_2", 0.5, -0.2, "red"), cam=False), out=["defer"],
  note="'shiny' and the washed aside have no slot: reported, defer")
I("the notebook thats half open",
  pick(O("notebook"), un=["half open"]),
  scene=S(o("notebook_1", 0.5, 0.2, size=(0.2, 0.15, 0.02)), o("notebook_2", 0.5, -0.2, size=(0.2, 0.15, 0.02)),
          cam=False), out=["defer"], note="a condition word with no attribute key: reported, defer")

# ----------------------------------------------------------------------------- plain
sec(H, "plain", C, first=101)
I("the blue bath towel",
  pick(O("bath towel", "blue")),
  scene=S(o("bath-towel_1", 0.5, 0.2, "blue", cat="bath towel", size=(0.2, 0.15, 0.03)),
          o("bath-towel_2", 0.5, -0.2, "white", cat="bath towel", size=(0.2, 0.15, 0.03)),
          cam=False), out=["bath-towel_1"], note="multi-word name as said; only bath-towel_1 is blue")
I("black remote control",
  pick(O("remote control", "black")),
  scene=S(o("remote-control_1", 0.5, 0.2, "black", cat="remote control", size=(0.05, 0.18, 0.02)),
          o("remote-control_2", 0.5, -0.2, "silver", cat="remote control", size=(0.05, 0.18, 0.02)), cam=False),
  out=["remote-control_1"], note="multi-word name as said; only one black")
I("green one of the bottles",
  pick(O("bottle", "green")),
  scene=S(o("bottle_1", 0.5, 0.2, "green"), o("bottle_2", 0.5, -0.2, "white"), cam=False), out=["bottle_1"],
  note="'one of the bottles' supplies the category; only bottle_1 is green")
I("the pink eraser",
  pick(O("eraser", "pink")),
  scene=S(o("eraser_1", 0.5, 0.2, "pink", size=(0.05, 0.02, 0.01)), o("eraser_2", 0.5, -0.2, "white", size=(0.05, 0.02, 0.01)),
          cam=False), out=["eraser_1"], note="only eraser_1 is pink")
I("its the orange not the orange ball",
  pick(O("orange", ex=[O("ball", "orange")])), cls="negation",
  scene=S(o("orange_1", 0.5, 0.2, "orange"), o("ball_1", 0.5, -0.2, "orange"), cam=False), out=["orange_1"],
  note="'its' framing; the fruit named orange, the orange ball excluded (it is no orange by category anyway)")

# ----------------------------------------------------------------------------- multiword / part / region
sec(H, "multiword", C, first=101)
I("the travel mug with the flip lid, the silver one",
  pick(O("travel mug", "silver"), un=["flip lid"]),
  scene=S(o("travel-mug_1", 0.5, 0.2, "silver", cat="travel mug", size=(0.08, 0.08, 0.18)),
          o("travel-mug_2", 0.5, -0.2, "black", cat="travel mug", size=(0.08, 0.08, 0.18)), cam=False),
  out=["defer"], note="'with the flip lid' names a part feature the program cannot carry: reported, defer")
I("the little glass salt shaker",
  pick(O("salt shaker", s="small", m="glass")),
  scene=S(o("salt-shaker_1", 0.5, 0.2, material="glass", size_attr="small", size=(0.03, 0.03, 0.07)),
          o("salt-shaker_2", 0.5, -0.2, material="glass", size_attr="large", size=(0.05, 0.05, 0.12)), cam=False),
  out=["salt-shaker_1"], note="little -> small, glass = material; salt-shaker_1")
sec(H, "part", C, first=101)
I("the cup sitting on the lower shelf of the bookcase",
  pick(O("cup"), on(O("shelf", part="lower shelf", of=O("bookcase")))),
  scene=S(o("bookcase_1", 0.65, 0.0, "brown", size=(0.3, 0.5, 0.6)),
          o("shelf_1", 0.65, 0.0, "brown", size=(0.28, 0.48, 0.02), z=0.15, part_of="bookcase_1", part="lower shelf",
            receptacle=True),
          o("shelf_2", 0.65, 0.0, "brown", size=(0.28, 0.48, 0.02), z=0.45, part_of="bookcase_1", part="upper shelf",
            receptacle=True),
          o("cup_1", 0.65, 0.1, "white", z=0.21), o("cup_2", 0.65, -0.1, "white", z=0.51), cam=False), out=["cup_1"],
  note="a part as the anchor: cup_1 stands on the bookcase's lower shelf, cup_2 on the upper one")
sec(H, "region", C, first=101)
I("the die in the front left corner of the table",
  pick(O("die"), on(T("front_left"))),
  scene=S(table(), o("die_1", 0.2, 0.45, "white", cat="die", size=(0.02, 0.02, 0.02)),
          o("die_2", 0.75, -0.4, "white", cat="die", size=(0.02, 0.02, 0.02)), cam=False), out=["die_1"],
  note="region front_left of the table (robot frame) holds die_1 only")
