"""heldout9, part D (author F15, ids 101-199 of each class): the session's final untouched
split. Parts D-F: ``crowd-6`` (this file), ``benchmark-paraphrase-8`` (part E),
``non-native-5`` and ``busy-parent`` (part F).

``crowd-6``: referring descriptions of one object among look-alikes on a table, typed by crowd
workers for someone else (RefCOCO-style): lower case, little punctuation, run-ons, hedges,
restated heads, chat spellings, the odd mistake.

Written by hand from the program schema (``language/query.py``), data/corpus/README.md's
conventions and the call format of kit.py / build.py only: no parser, grounder or bench was
run on these items; no parser source, parser test, corpus jsonl or other items file's
sentences or scenes were read. Scene frames as in kit.py: robot left = +y, front = nearer the
robot (small x); the standard external camera stands across the table (its left = -y, its
front = large x). With no cue a directional word is read in every frame the scene offers, so
a scene meant to execute one has no camera (``cam=False``); a scene with the camera whose
frames disagree defers. Every object that receives a place fits by docs/grounding.md's rule
and is a receptacle. A scene with a table region holds ``table_1`` (top at z = 0). Any
primitive with an unparsed span defers.

Conventions applied in parts D-F beyond data/corpus/README.md (each consistent with it):

- Crowd descriptions with no verb are a pick; a restated head adds its modifiers to the one
  phrase ("fourth tin from the left end, i think its the green one"; "the small plate, the
  little one"; "the middle plate. the one in the middle"); "pls", "lol", "just", a hedging "i
  think" are consumed; "number two" = second; "counting from the right" = from the right; "out
  of the 3 bowls" restates the set (no count); "in the pic" with a rank or a side = camera cue.
- Negation / exclusion: "the X, not the Y one" with Y a colour or material = an ``exclude``
  entry with that attribute and no category (query.py's own example); a negated phrase whose
  noun is said keeps it ("the cup red, not the cup blue", "don't take the spoon of metal, take
  the spoon of wood"); "any of the Xs except", "anything but", "except of" = exclude (one X
  unless "every"); "which is not on" / "what is not in" = a negated anchor.
- Relations: "by" = near; "on top of" = on; "near of" / "under of" = near / under.
- Look-alike and synonym labels (lexicon: book ~ notebook, remote ~ phone, cup ~ mug) are kept
  out of scenes meant to execute unless they differ by a stated attribute.
- Benchmark wording: "X goes on Y", "X and Y both go into Z" = puts; "relocate", "transfer",
  "carry X over to Y", "slide X over to Y", "stow X inside Y", "lay X in Y", "set it down
  inside Y", "pick X up and drop it into Y", "stack X on top of Y", "move X so it ends up left of Y" =
  put (a stacked-on block is
  marked receptacle); "move over to X, then lift it" = pick X; "Task:" is a label; "the
  cabinet's top drawer" = part ``top drawer`` with ``part_of`` the cabinet; "sitting at the
  table center" = a source region; "the left part of the table" = the left region.
- Learner English: adjectives after the noun are the same attributes ("the bottle green
  small"); "more near to you" (no "than") = frontmost + robot cue; "more tall than" =
  ``taller_than``; "him" for an object = it; "make X go inside Y" = put; "leave it on Y" after
  the pick = place it on Y; "I want say" marks a self-correction like "I mean"; "First X you put
  in Y, after also Z" = Z too; "you can ...?" is a request frame; "left of me and left of you"
  for one word = frame conflict.
- Busy parent: a request broken off with "- hang on -" and restarted keeps the restarted one;
  "real quick" is a manner filler; "ugh, no" corrects the whole phrase (the elided noun is the
  retracted one's); "same with X" after a put = X too; "the one you've got" = the held object;
  "grab that" after a phrase names the same object; what a child did with an object ("he was
  chewing on") is a relative clause the program cannot carry: reported.
"""

from build import I, sec
from kit import *

H = "heldout9"
#: Sizes of this part's categories not in kit.SIZES (w, d, h in metres).
SZ = {
    "jar": (0.08, 0.08, 0.12), "candle": (0.06, 0.06, 0.12), "tin": (0.08, 0.08, 0.08),
    "glass": (0.07, 0.07, 0.12), "plant pot": (0.12, 0.12, 0.12), "coaster": (0.1, 0.1, 0.01),
    "notebook": (0.2, 0.15, 0.02), "remote": (0.18, 0.05, 0.02), "phone": (0.15, 0.07, 0.01),
    "teapot": (0.18, 0.13, 0.14), "marker": (0.13, 0.02, 0.02), "vase": (0.1, 0.1, 0.22),
    "pepper grinder": (0.05, 0.05, 0.18), "salt shaker": (0.04, 0.04, 0.09), "glasses case": (0.16, 0.06, 0.04),
    "hot sauce bottle": (0.05, 0.05, 0.17), "soy sauce bottle": (0.05, 0.05, 0.17), "box": (0.12, 0.08, 0.16),
    "stapler": (0.16, 0.04, 0.05), "tape dispenser": (0.12, 0.06, 0.07), "water bottle": (0.07, 0.07, 0.24),
    "lip balm": (0.02, 0.02, 0.07), "hair clip": (0.07, 0.03, 0.02), "sticky note pad": (0.08, 0.08, 0.02),
    "pear": (0.07, 0.07, 0.1), "thermos": (0.08, 0.08, 0.25), "napkin": (0.12, 0.12, 0.01),
    "fruit bowl": (0.22, 0.22, 0.09), "pencil cup": (0.08, 0.08, 0.11), "spice jar": (0.05, 0.05, 0.1),
    "eraser": (0.05, 0.02, 0.01), "key": (0.06, 0.02, 0.005), "key ring": (0.06, 0.06, 0.01),
    "mouse": (0.11, 0.06, 0.04), "headphone case": (0.18, 0.16, 0.06), "scissors": (0.17, 0.07, 0.015),
}


def b(oid: str, x: float, y: float, c: str | None = None, *, cat: str | None = None, **kw) -> dict:
    """A scene object sized from SZ (then kit.SIZES)."""
    name = cat or oid.rsplit("_", 1)[0].replace("-", " ")
    if "size" not in kw and name in SZ:
        kw["size"] = SZ[name]
    return o(oid, x, y, c, cat=name, **kw)


def line(cat: str, n: int, *, x: float = 0.5, y0: float = 0.3, dy: float = -0.2, colors=None, **kw) -> list:
    """n objects of one category across the table: ``cat_1`` the robot's leftmost (largest y)."""
    cols = colors or [None] * n
    return [b(f"{cat.replace(' ', '-')}_{i + 1}", x, round(y0 + i * dy, 3), cols[i], cat=cat, **kw) for i in range(n)]


def table() -> dict:
    return o("table_1", 0.5, 0.0, cat="table", z=-0.01)


C = "crowd-6"

# ----------------------------------------------------------------------------- ordinal
sec(H, "ordinal", C, first=101)
I("2nd jar from left",
  pick(O("jar"), af=[("leftmost", 2)]),
  scene=S(*line("jar", 4), cam=False), out=["jar_2"],
  note="robot frame only (no camera): jar_2 is second from the left")
I("third candle counting from the right",
  pick(O("candle"), af=[("rightmost", 3)]),
  scene=S(*line("candle", 4, colors=["white", "white", "white", "red"]), cam=False), out=["candle_2"],
  note="four candles, candle_4 rightmost; third from the right = candle_2")
I("the cup thats second from the right in the pic",
  pick(O("cup"), af=[("rightmost", 2)], cue="camera"),
  scene=S(*line("cup", 4)), out=["cup_2"],
  note="'in the pic' with a rank = camera cue; the camera's right is the robot's left (+y): cup_1 then cup_2")
I("fourth tin from the left end, i think its the green one",
  pick(O("tin", c="green"), af=[("leftmost", 4)]),
  scene=S(*line("tin", 5, y0=0.4, colors=["green", "green", "green", "green", "red"]), cam=False), out=["tin_4"],
  note="the restated 'green one' joins the phrase; tins 1-4 are green, tin_5 red, so the fourth from the "
       "left is tin_4 whether the rank runs over all tins or over the green ones; 'i think' is a hedge")
I("glass number two counting from the front",
  pick(O("glass"), af=[("frontmost", 2)]),
  scene=S(b("glass_1", 0.3, 0.1), b("glass_2", 0.45, 0.1), b("glass_3", 0.6, 0.1), b("bowl_1", 0.45, -0.2), cam=False),
  out=["glass_2"], note="three glasses in a column away from the robot; the second from the front is glass_2")

# ----------------------------------------------------------------------------- superlative
sec(H, "superlative", C, first=101)
I("the biggest of the plant pots",
  pick(O("plant pot"), af=["largest"]),
  scene=S(b("plant-pot_1", 0.5, 0.3, size=(0.1, 0.1, 0.1)), b("plant-pot_2", 0.5, 0.0, size=(0.18, 0.18, 0.17)),
          b("plant-pot_3", 0.5, -0.3, size=(0.13, 0.13, 0.12))),
  out=["plant-pot_2"], note="three plant pots of clearly different sizes; plant-pot_2 is the largest (frame-free)")
I("smallest one out of the 3 bowls",
  pick(O("bowl"), af=["smallest"]),
  scene=S(b("bowl_1", 0.5, 0.3, size=(0.16, 0.16, 0.07)), b("bowl_2", 0.5, 0.0, size=(0.09, 0.09, 0.05)),
          b("bowl_3", 0.5, -0.3, size=(0.14, 0.14, 0.06))),
  out=["bowl_2"], note="'out of the 3 bowls' restates the set (no count); bowl_2 is clearly the smallest")
I("candle closest to the teapot",
  pick(O("candle"), closest(O("teapot"))),
  scene=S(b("teapot_1", 0.5, 0.0), b("candle_1", 0.5, 0.17), b("candle_2", 0.5, 0.38), b("candle_3", 0.7, -0.35)),
  out=["candle_1"], note="one teapot; candle_1 is 0.17 m from it, the others over 0.35 m")
I("the bottle furthest away from the blue mug",
  pick(O("bottle"), farthest(O("mug", c="blue"))),
  scene=S(b("mug_1", 0.4, 0.35, "blue"), b("mug_2", 0.4, -0.35, "red"), b("bottle_1", 0.6, 0.25),
          b("bottle_2", 0.6, 0.0), b("bottle_3", 0.6, -0.3)),
  out=["bottle_3"], note="the anchor colour counts: farthest from the blue mug (+y) is bottle_3; from the red one it "
                         "would be bottle_1")

# ----------------------------------------------------------------------------- middle
sec(H, "middle", C, first=101)
I("middle notebook :)",
  pick(O("notebook"), af=["middle"]),
  scene=S(*line("notebook", 3, dy=-0.25), cam=False), out=["notebook_2"],
  note="three notebooks in a row; notebook_2 is the middle one; the emoticon is consumed")
I("the one in the middle of the three coasters",
  pick(O("coaster"), af=["middle"]),
  scene=S(*line("coaster", 3, colors=["brown", "brown", "black"]), cam=False), out=["coaster_2"],
  note="'of the three' restates the set (no count); coaster_2 is in the middle")
I("center mug pls",
  pick(O("mug"), af=["center"]),
  scene=S(b("mug_1", 0.5, 0.0), b("mug_2", 0.3, 0.38), b("mug_3", 0.72, -0.38), cam=False), out=["mug_1"],
  note="'the center X' = anchor-free center ('pls' consumed); mug_1 sits at the table centre, the others far out")

# ----------------------------------------------------------------------------- negation
sec(H, "negation", C, first=101)
I("the remote, not the black one",
  pick(O("remote", ex=[X("black")])),
  scene=S(b("remote_1", 0.5, 0.2, "black"), b("remote_2", 0.5, -0.15, "gray"), b("phone_1", 0.35, 0.0, "black")),
  out=["remote_2"], note="two remotes; the black one is excluded, the gray one is left")
I("glass which is not on the coaster",
  pick(O("glass"), on(O("coaster"), neg=True)),
  scene=S(b("coaster_1", 0.5, 0.2), b("glass_1", 0.5, 0.2, z=0.07), b("glass_2", 0.5, -0.2)),
  out=["glass_2"], note="'which is not' = 'that is not': a negated on-anchor; glass_1 stands on the only coaster")
I("apple but not the green one, the red apple",
  pick(O("apple", c="red", ex=[X("green")])),
  scene=S(b("apple_1", 0.5, 0.25, "green"), b("apple_2", 0.5, 0.0, "red"), b("apple_3", 0.5, -0.25, "yellow")),
  out=["apple_2"], note="one phrase: red apple, green excluded; apple_2 is the only red apple")

# ----------------------------------------------------------------------------- exclusion
sec(H, "exclusion", C, first=101)
I("any of the markers except the red one",
  pick(O("marker", ex=[X("red")])),
  scene=S(b("marker_1", 0.5, 0.2, "red"), b("marker_2", 0.5, -0.1, "blue"), b("marker_3", 0.35, 0.0, "red")),
  out=["marker_2"], note="'any of the Xs' is one X; both red markers excluded, marker_2 the only other one")
I("a candle, anything but the white one",
  pick(O("candle", ex=[X("white")])),
  scene=S(b("candle_1", 0.5, 0.25, "white"), b("candle_2", 0.5, 0.0, "purple"), b("candle_3", 0.5, -0.25, "white")),
  out=["candle_2"], note="'anything but the white one' excludes white candles; candle_2 is the only other")

# ----------------------------------------------------------------------------- relation
sec(H, "relation", C, first=101)
I("cup next to the teapot",
  pick(O("cup"), nxt(O("teapot"))),
  scene=S(b("teapot_1", 0.5, 0.0), b("cup_1", 0.5, 0.15), b("cup_2", 0.5, -0.4), b("cup_3", 0.75, 0.35)),
  out=["cup_1"], note="cup_1 stands right beside the teapot; the other cups are 0.4 m away")
I("the jar behind the blue bowl",
  pick(O("jar"), behind(O("bowl", c="blue"))),
  scene=S(b("bowl_1", 0.4, 0.2, "blue"), b("bowl_2", 0.4, -0.2, "red"), b("jar_1", 0.58, 0.2), b("jar_2", 0.58, -0.2),
          cam=False),
  out=["jar_1"], note="robot frame only: jar_1 is behind the blue bowl, jar_2 behind the red bowl")
I("phone on top of the notebook",
  pick(O("phone"), on(O("notebook"))),
  scene=S(b("notebook_1", 0.5, 0.2), b("phone_1", 0.5, 0.2, "black", z=0.025), b("phone_2", 0.5, -0.2, "black")),
  out=["phone_1"], note="two black phones; phone_1 lies on the notebook")
I("apple thats to the left of the banana",
  pick(O("apple"), left(O("banana"))),
  scene=S(b("banana_1", 0.5, 0.0), b("apple_1", 0.5, 0.2, "red"), b("apple_2", 0.5, -0.2, "red"), cam=False),
  out=["apple_1"], note="robot frame only: apple_1 (+y) is left of the banana")
I("the lemon thats in the red bowl",
  pick(O("lemon"), in_(O("bowl", c="red"))),
  scene=S(b("bowl_1", 0.5, 0.2, "red"), b("bowl_2", 0.5, -0.2, "blue"), b("lemon_1", 0.5, 0.2, z=0.04),
          b("lemon_2", 0.5, -0.2, z=0.04)),
  out=["lemon_1"], note="one lemon in each bowl; lemon_1 is in the red one")

# ----------------------------------------------------------------------------- attribute
sec(H, "attribute", C, first=101)
I("mug thats green",
  pick(O("mug", c="green")),
  scene=S(b("mug_1", 0.5, 0.25, "green"), b("mug_2", 0.5, 0.0, "white"), b("bottle_1", 0.5, -0.25, "green")),
  out=["mug_1"], note="'thats green' restates the colour; one green mug, the green bottle is another category")
I("small white bowl, not the big one",
  pick(O("bowl", c="white", s="small", ex=[X(s="large")])),
  scene=S(b("bowl_1", 0.5, 0.3, "white", size=(0.1, 0.1, 0.05), size_attr="small"),
          b("bowl_2", 0.5, 0.0, "white", size=(0.2, 0.2, 0.08), size_attr="large"),
          b("bowl_3", 0.5, -0.3, "red", size=(0.1, 0.1, 0.05), size_attr="small")),
  out=["bowl_1"], note="only bowl_1 is both small and white; the big one is excluded too")
I("the wood spoon not the metal one",
  pick(O("spoon", m="wood", ex=[X(m="metal")])),
  scene=S(b("spoon_1", 0.5, 0.2, material="metal"), b("spoon_2", 0.5, -0.1, material="wood")),
  out=["spoon_2"], note="wood spoon, metal excluded; spoon_2 is the wooden one")
I("the vase made out of glass",
  pick(O("vase", m="glass")),
  scene=S(b("vase_1", 0.5, 0.2, "white", material="ceramic"), b("vase_2", 0.5, -0.1, material="glass")),
  out=["vase_2"], note="'made out of glass' = material glass; vase_2 is the glass one")

# ----------------------------------------------------------------------------- multiword
sec(H, "multiword", C, first=101)
I("pepper grinder by the salt shaker",
  pick(O("pepper grinder"), near(O("salt shaker"))),
  scene=S(b("salt-shaker_1", 0.5, -0.2), b("pepper-grinder_1", 0.5, -0.1), b("pepper-grinder_2", 0.5, 0.3),
          b("pepper_1", 0.6, -0.3, "red")),
  out=["pepper-grinder_1"], note="'by' = near; pepper-grinder_1 stands beside the one salt shaker")
I("the glasses case on the right",
  pick(O("glasses case"), af=["rightmost"]),
  scene=S(b("glasses-case_1", 0.5, 0.2), b("glasses-case_2", 0.5, -0.2), b("glass_1", 0.5, -0.4), cam=False),
  out=["glasses-case_2"], note="robot frame only; the glass is another category; glasses-case_2 is the right one")
I("hot sauce bottle i think",
  pick(O("hot sauce bottle")),
  scene=S(b("hot-sauce-bottle_1", 0.5, 0.15, "red"), b("soy-sauce-bottle_1", 0.5, -0.15, "black"),
          b("bottle_1", 0.4, 0.0)),
  out=["hot-sauce-bottle_1"], note="the whole name picks the hot sauce bottle over the soy sauce bottle")

# ----------------------------------------------------------------------------- comparative
sec(H, "comparative", C, first=101)
I("the bigger of the two teapots",
  pick(O("teapot"), af=["largest"]),
  scene=S(b("teapot_1", 0.5, 0.2, size=(0.14, 0.1, 0.11)), b("teapot_2", 0.5, -0.2, size=(0.22, 0.16, 0.18))),
  out=["teapot_2"], note="'the bigger of the two X' = largest; teapot_2 is clearly bigger")
I("the box that is smaller than the book",
  pick(O("box"), A("smaller_than", O("book"))),
  scene=S(b("book_1", 0.5, 0.0), b("box_1", 0.5, 0.25, size=(0.08, 0.06, 0.02)), b("box_2", 0.5, -0.3, size=(0.3, 0.2, 0.15))),
  out=["box_1"], note="box_1 is smaller than the book in every dimension, box_2 much bigger")
I("jar taller than the mug",
  pick(O("jar"), A("taller_than", O("mug"))),
  scene=S(b("mug_1", 0.5, 0.0), b("jar_1", 0.5, 0.25, size=(0.08, 0.08, 0.2)), b("jar_2", 0.5, -0.25, size=(0.08, 0.08, 0.06))),
  out=["jar_1"], note="mug 0.10 m high; jar_1 0.20 m, jar_2 0.06 m")

# ----------------------------------------------------------------------------- unparsed
sec(H, "unparsed", C, first=101)
I("the chipped mug on the left",
  pick(O("mug"), af=["leftmost"], un=["chipped"]),
  scene=S(*line("mug", 2, dy=-0.3), cam=False), out=["defer"],
  note="condition word 'chipped' has no slot: reported, the pick defers")
I("bowl with the spoon sticking out of it",
  pick(O("bowl"), un=["spoon sticking out of it"]),
  scene=S(*line("bowl", 2, dy=-0.3)), out=["defer"],
  note="a clause about contents the program cannot carry: reported from its first content word; defers")
I("candle that's half burnt",
  pick(O("candle"), un=["half burnt"]),
  scene=S(*line("candle", 3)), out=["defer"], note="condition 'half burnt' reported; defers")

# ----------------------------------------------------------------------------- typo
sec(H, "typo", C, first=101)
I("the blu cup on teh right",
  pick(O("cup", c="blue"), af=["rightmost"]),
  scene=S(*line("cup", 3, colors=["blue", "blue", "red"]), cam=False), out=["cup_2"],
  note="typos corrected (blue, the); of the two blue cups cup_2 is the right one (cup_3 is red)")
I("bananna closest to the plaet",
  pick(O("banana"), closest(O("plate"))),
  scene=S(b("plate_1", 0.5, 0.3), b("banana_1", 0.5, 0.08), b("banana_2", 0.5, -0.35)),
  out=["banana_1"], note="typos corrected (banana, plate); banana_1 is much nearer the plate")

# ----------------------------------------------------------------------------- correction
sec(H, "correction", C, first=101)
I("the red candle, sorry, the orange one",
  pick(O("candle", c="orange")),
  scene=S(b("candle_1", 0.5, 0.2, "red"), b("candle_2", 0.5, -0.1, "orange")), out=["candle_2"],
  note="the later phrase replaces the retracted 'red candle'; the noun is the retracted phrase's")
I("left jar no wait right jar",
  pick(O("jar"), af=["rightmost"]),
  scene=S(*line("jar", 3), cam=False), out=["jar_3"], note="'no wait' corrects: the right jar; robot frame only")

# ----------------------------------------------------------------------------- cue-scope
sec(H, "cue-scope", C, first=101)
I("from the cameras view the cup on the left",
  pick(O("cup"), af=["leftmost"], cue="camera"),
  scene=S(*line("cup", 3)), out=["cup_3"], note="camera cue: the camera's left is the robot's right (-y): cup_3")
I("the leftmost book from where i'm sitting",
  pick(O("book"), af=["leftmost"], cue="user"),
  scene=S(*line("book", 3, dy=-0.25), user=True), out=["book_3"],
  note="'from where i'm sitting' = user cue; the user stands across the table, their left is -y: book_3")

# ----------------------------------------------------------------------------- frame-conflict
sec(H, "frame-conflict", C, first=101)
I("mug on the left, my left and also the robots left",
  pick(O("mug"), af=["leftmost"], conflict=("user", "robot")),
  scene=S(*line("mug", 3), user=True), out=["defer"],
  note="two frames stated together for one word: frame conflict, clarify the frame")

# ----------------------------------------------------------------------------- plain
sec(H, "plain", C, first=101)
I("pear",
  pick(O("pear")),
  scene=S(b("pear_1", 0.5, 0.1), b("apple_1", 0.5, -0.2, "red"), b("orange_1", 0.4, 0.3, "orange")), out=["pear_1"],
  note="a one-word description: the one pear")
I("just the stapler lol",
  pick(O("stapler")),
  scene=S(b("stapler_1", 0.5, 0.0, "black"), b("tape-dispenser_1", 0.5, 0.25), b("eraser_1", 0.5, -0.25)),
  out=["stapler_1"], note="one stapler on the desk; 'just' and 'lol' consumed")
I("the key ring pls",
  pick(O("key ring")),
  scene=S(b("key-ring_1", 0.5, 0.1), b("key_1", 0.5, -0.2), b("key_2", 0.4, 0.3)), out=["key-ring_1"],
  note="the whole name 'key ring'; the loose keys are another category")
I("its the thermos",
  pick(O("thermos")),
  scene=S(b("thermos_1", 0.5, 0.1, "silver"), b("notebook_1", 0.5, -0.2, "blue"), b("mug_1", 0.4, 0.3)),
  out=["thermos_1"], note="a leading 'its' is a function word; one thermos among other desk things")
I("lip balm, theres only one",
  pick(O("lip balm")),
  scene=S(b("lip-balm_1", 0.5, 0.0), b("marker_1", 0.5, 0.2, "black"), b("hair-clip_1", 0.5, -0.2)),
  out=["lip-balm_1"], note="the one lip balm; the remark about the count adds nothing (no count)")

# ----------------------------------------------------------------------------- plain (more)
sec(H, "plain", C, first=101)
I("that tape dispenser",
  pick(O("tape dispenser")),
  scene=S(b("tape-dispenser_1", 0.5, 0.1), b("stapler_1", 0.5, -0.15), b("eraser_1", 0.4, 0.3)),
  out=["tape-dispenser_1"], note="'that' as a determiner; one tape dispenser")
I("the computer mouse thx",
  pick(O("computer mouse")),
  scene=S(b("computer-mouse_1", 0.5, 0.05, "black", size=(0.11, 0.06, 0.04)), b("phone_1", 0.5, -0.2, "black")),
  out=["computer-mouse_1"], note="the whole name as said; one mouse")
I("headphone case pls",
  pick(O("headphone case")),
  scene=S(b("headphone-case_1", 0.5, 0.1), b("glasses-case_1", 0.5, -0.2)), out=["headphone-case_1"],
  note="the whole name picks the headphone case over the glasses case")
I("the sticky note pad",
  pick(O("sticky note pad")),
  scene=S(b("sticky-note-pad_1", 0.5, 0.1, "yellow"), b("notebook_1", 0.5, -0.2)), out=["sticky-note-pad_1"],
  note="one sticky note pad")

# ----------------------------------------------------------------------------- deferring scenes
sec(H, "ordinal", C, first=101)
I("candle that's second from the left",
  pick(O("candle"), af=[("leftmost", 2)]),
  scene=S(*line("candle", 4)), out=["defer"],
  note="no cue and the camera is in the scene: robot frame gives candle_2, the camera's candle_3; frames disagree")
sec(H, "attribute", C, first=101)
I("black bowl i think, should be just one",
  pick(O("bowl", c="black")),
  scene=S(b("bowl_1", 0.5, 0.2, "blue"), b("bowl_2", 0.5, -0.15, "white")), out=["defer"],
  note="no bowl is black (both colours stated clearly): missing target, never the nearest fit; the count remark adds "
       "nothing")
I("the red apple pls",
  pick(O("apple", c="red")),
  scene=S(b("apple_1", 0.5, 0.25, "red"), b("apple_2", 0.5, -0.05, "red"), b("apple_3", 0.5, -0.3, "green")),
  out=["defer"], note="two red apples and nothing else tells them apart: ambiguous")
