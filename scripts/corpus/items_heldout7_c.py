"""heldout7, part C (author F10, ids 001-099 of each class): voices ``board-games`` (friends
at a game night: dice, meeples, pawns, cards, a dice tray, an hourglass, a game box with an
insert) and ``garage-sale`` (a seller and buyers at a yard sale: lamps, mugs, vases, teacups,
paperbacks, a cash box, prices). Frames, scenes and the conventions beyond
data/corpus/README.md: see ``items_heldout7_a.py``'s docstring (one list for parts A-C).
"""

from build import I, sec
from kit import *

H = "heldout7"
#: Sizes of this part's categories not in kit.SIZES (w, d, h in metres).
SZ = {
    "die": (0.02, 0.02, 0.02), "dice tray": (0.25, 0.18, 0.04), "meeple": (0.02, 0.01, 0.025),
    "pawn": (0.025, 0.025, 0.04), "card": (0.09, 0.06, 0.003), "hourglass": (0.06, 0.06, 0.1),
    "score pad": (0.15, 0.1, 0.01), "rulebook": (0.28, 0.28, 0.01), "game box": (0.3, 0.3, 0.08),
    "board": (0.4, 0.4, 0.01), "timer": (0.06, 0.06, 0.1), "shelf": (0.4, 0.3, 0.02),
    "coin": (0.025, 0.025, 0.003), "compartment": (0.26, 0.13, 0.05), "box": (0.3, 0.3, 0.3),
    "lamp": (0.15, 0.15, 0.35), "mug": (0.09, 0.09, 0.1), "vase": (0.1, 0.1, 0.25),
    "candle holder": (0.07, 0.07, 0.12), "teapot": (0.2, 0.14, 0.15), "teacup": (0.09, 0.09, 0.07),
    "saucer": (0.15, 0.15, 0.02), "shoebox": (0.32, 0.2, 0.12), "paperback": (0.18, 0.11, 0.03),
    "crate": (0.4, 0.3, 0.25), "snow globe": (0.1, 0.1, 0.12), "music box": (0.14, 0.1, 0.08),
    "figurine": (0.06, 0.06, 0.12), "cookbook": (0.25, 0.2, 0.03), "book": (0.22, 0.15, 0.03),
    "price gun": (0.18, 0.05, 0.12), "jewellery box": (0.2, 0.14, 0.1), "tray": (0.18, 0.12, 0.03),
    "ring": (0.02, 0.02, 0.01), "lava lamp": (0.12, 0.12, 0.4), "desk lamp": (0.2, 0.15, 0.35),
    "candlestick": (0.08, 0.08, 0.25), "owl": (0.08, 0.08, 0.14), "jug": (0.14, 0.12, 0.2),
    "cash box": (0.25, 0.18, 0.1), "radio": (0.25, 0.1, 0.15), "picture frame": (0.2, 0.03, 0.25),
    "salt and pepper set": (0.12, 0.06, 0.09), "toaster": (0.28, 0.18, 0.2), "mirror": (0.3, 0.03, 0.4),
    "biscuit tin": (0.2, 0.2, 0.08),
}


def b(oid: str, x: float, y: float, c: str | None = None, **kw) -> dict:
    """A scene object whose category comes from the id; sizes from SZ when listed."""
    cat = kw.pop("cat", None) or oid.rsplit("_", 1)[0].replace("-", " ")
    if "size" not in kw and cat in SZ:
        kw["size"] = SZ[cat]
    return o(oid, x, y, c, cat=cat, **kw)


def table() -> dict:
    """The work surface as an object (top at z = 0), for table regions."""
    return o("table_1", 0.55, 0.0, cat="table", size=(1.0, 1.2, 0.02), z=-0.01, graspable=False)


# ================================================================ board-games

sec(H, "plain", "board-games")
I("pass me the hourglass", pick(O("hourglass")),
  scene=S(b("hourglass_1", 0.45, 0.15), b("hourglass_2", 0.45, -0.15), b("score-pad_1", 0.65, 0.0)),
  out=["defer"], note="two identical hourglasses: ambiguous")
I("put the score pad on the game box", put(O("score pad"), on(O("game box"))),
  scene=S(b("score-pad_1", 0.35, 0.2), b("game-box_1", 0.65, -0.1, receptacle=True), b("card_1", 0.35, -0.25)),
  out=["score-pad_1", "game-box_1"], note="the box lid carries the pad")
I("Okay can someone hand me the rulebook", pick(O("rulebook")),
  scene=S(b("rulebook_1", 0.55, 0.0), b("score-pad_1", 0.35, 0.3), b("game-box_1", 0.35, -0.3)),
  out=["rulebook_1"], note="a request to the room, consumed; one rulebook")

sec(H, "ordinal", "board-games")
I("the fourth meeple from the front", pick(O("meeple"), af=[("frontmost", 4)]),
  scene=S(*col("meeple", 5, y=0.0, x0=0.3, dx=0.08, colors=["blue"] * 5, size=SZ["meeple"]), cam=False),
  out=["meeple_4"], note="five meeples in a column away from the robot, robot frame only: the fourth from its front")
I("grab the second-to-last card", pick(O("card"), af=[("last", 2)]),
  scene=S(*[b(f"card_{i + 1}", 0.5, 0.27 - 0.18 * i) for i in range(4)], cam=False),
  out=["defer"], note="four cards in a row and no end named: counted from the left end the second is card_2, from "
                      "the right end card_3; the readings disagree")

sec(H, "superlative", "board-games")
I("the die farthest from the dice tray", pick(O("die"), farthest(O("dice tray"))),
  scene=S(b("dice-tray_1", 0.6, 0.25), b("die_1", 0.45, 0.05, "red"), b("die_2", 0.35, -0.35, "red"),
          b("die_3", 0.55, 0.0, "red")),
  out=["die_2"], note="die_2 is about 65 cm from the tray, the others under 30 cm")

sec(H, "middle", "board-games")
I("the middle card of the three", pick(O("card"), af=["middle"]),
  scene=S(b("card_1", 0.5, 0.2), b("card_2", 0.5, 0.0), b("card_3", 0.5, -0.2)),
  out=["card_2"], note="three cards in a row: the middle one in every frame")

sec(H, "negation", "board-games")
I("the pawn that's not on the board", pick(O("pawn"), on(O("board"), neg=True)),
  scene=S(b("board_1", 0.6, 0.1, receptacle=True), b("pawn_1", 0.6, 0.15, "green", z=0.03),
          b("pawn_2", 0.35, -0.3, "green")),
  out=["pawn_2"], note="pawn_1 stands on the board, pawn_2 beside it on the table")

sec(H, "exclusion", "board-games")
I("any meeple except the yellow ones", pick(O("meeple", ex=[X("yellow")])),
  scene=S(b("meeple_1", 0.45, 0.2, "yellow"), b("meeple_2", 0.45, 0.05, "yellow"), b("meeple_3", 0.45, -0.15,
          "red")),
  out=["meeple_3"], note="both yellow meeples are excluded; one red left")

sec(H, "other", "board-games")
I("put the blue die in the dice tray and the other die on the board",
  put(O("die", "blue"), in_(O("dice tray"))), put(O("die", other=True), on(O("board"))),
  scene=S(b("die_1", 0.35, 0.2, "blue"), b("die_2", 0.35, -0.05, "white"), b("dice-tray_1", 0.65, 0.25),
          b("board_1", 0.65, -0.2, receptacle=True)),
  out=["die_1", "dice-tray_1", "die_2", "board_1"], note="two dice: 'the other' is the white one")
I("and now the other pawn", pick(O("pawn", other=True)),
  scene=S(b("pawn_1", 0.45, 0.15, "black"), b("pawn_2", 0.45, -0.15, "black")),
  out=["defer"], note="no earlier primitive to contrast with: 'the other' cannot be resolved, it clarifies")

sec(H, "correction", "board-games")
I("the green pawn, wait no, make it the red pawn", pick(O("pawn", "red")),
  scene=S(b("pawn_1", 0.45, 0.2, "green"), b("pawn_2", 0.45, -0.1, "red"), b("pawn_3", 0.6, 0.05, "blue")),
  out=["pawn_2"], note="the correction replaces green by red")

sec(H, "coordination", "board-games")
I("put the hourglass and the score pad in the game box",
  put(O("hourglass"), in_(O("game box"))), put(O("score pad"), in_(O("game box"))),
  scene=S(b("hourglass_1", 0.35, 0.2), b("score-pad_1", 0.35, -0.1), b("game-box_1", 0.65, 0.0,
          receptacle=True)),
  out=["hourglass_1", "game-box_1", "score-pad_1", "game-box_1"], note="both fit the open box")

sec(H, "plural", "board-games")
I("put the dice in the dice tray", put(O("die", n="all"), in_(O("dice tray"))),
  scene=S(b("die_1", 0.35, 0.2, "white"), b("die_2", 0.35, 0.05, "white"), b("die_3", 0.35, -0.1, "white"),
          b("dice-tray_1", 0.65, 0.0)),
  out=[["die_1", "die_2", "die_3"], "dice-tray_1"] * 3, note="a bare plural: every die, one pair each")
I("grab three red meeples", pick(O("meeple", "red", n=3)),
  scene=S(b("meeple_1", 0.4, 0.25, "red"), b("meeple_2", 0.4, 0.1, "red"), b("meeple_3", 0.4, -0.05, "red"),
          b("meeple_4", 0.4, -0.2, "blue")),
  out=[["meeple_1", "meeple_2", "meeple_3"], "defer"], note="exactly three red; one gripper: the second pick waits")

sec(H, "ellipsis", "board-games")
I("put the red pawn on the board and the blue pawn there too",
  put(O("pawn", "red"), on(O("board"))), put(O("pawn", "blue"), on(DEST)),
  scene=S(b("pawn_1", 0.35, 0.2, "red"), b("pawn_2", 0.35, -0.05, "blue"), b("board_1", 0.65, 0.0,
          receptacle=True)),
  out=["pawn_1", "board_1", "pawn_2", "board_1"], note="'there too' = the same board")

sec(H, "relation", "board-games")
I("the card under the hourglass", pick(O("card"), under(O("hourglass"))),
  scene=S(b("card_1", 0.5, 0.2), b("hourglass_1", 0.5, 0.2, z=0.053), b("card_2", 0.5, -0.2)),
  out=["card_1"], note="the hourglass stands on card_1")

sec(H, "region", "board-games")
I("put the rulebook on the right side of the table", put(O("rulebook"), on(T("right"))),
  scene=S(table(), b("rulebook_1", 0.4, 0.25), b("game-box_1", 0.7, 0.3, receptacle=True), cam=False),
  out=["rulebook_1", "table_1"], note="the robot's right half of the table")

sec(H, "part", "board-games")
I("grab the coin out of the game box's left compartment",
  pick(O("coin"), in_(O("compartment", part="left compartment", of=O("game box")))),
  scene=S(b("game-box_1", 0.6, 0.0, graspable=False),
          b("compartment_left", 0.6, 0.07, cat="compartment", z=0.04, part_of="game-box_1", part="left compartment",
            receptacle=True, graspable=False),
          b("compartment_right", 0.6, -0.07, cat="compartment", z=0.04, part_of="game-box_1",
            part="right compartment", receptacle=True, graspable=False),
          b("coin_1", 0.6, 0.08, "gold", z=0.02), b("coin_2", 0.6, -0.08, "gold", z=0.02)),
  out=["coin_1"], note="one coin in each compartment; the left one holds coin_1")

sec(H, "multiword", "board-games")
I("hand me the score pad", pick(O("score pad")),
  scene=S(b("score-pad_1", 0.45, 0.2), b("notepad_1", 0.45, -0.15, size=(0.15, 0.1, 0.01)),
          b("rulebook_1", 0.7, 0.0)),
  out=["score-pad_1"], note="a score pad and a notepad are different labels")

sec(H, "attribute", "board-games")
I("the wooden die", pick(O("die", m="wood")),
  scene=S(b("die_1", 0.45, 0.15, material="wood"), b("die_2", 0.45, -0.15, material="plastic")),
  out=["die_1"], note="one wooden die")

sec(H, "comparative", "board-games")
I("the smaller of the two game boxes", pick(O("game box"), af=["smallest"]),
  scene=S(b("game-box_1", 0.45, 0.22, size=(0.3, 0.3, 0.08)), b("game-box_2", 0.45, -0.2, size=(0.2, 0.15, 0.05))),
  out=["game-box_2"], note="game-box_2 is clearly smaller")

sec(H, "cue-scope", "board-games")
I("From my side of the table: put the leftmost pawn on the board and the rightmost pawn in the box.",
  put(O("pawn"), on(O("board")), af=["leftmost"], cue="user"),
  put(O("pawn"), in_(O("box")), af=["rightmost"], cue="user"),
  scene=S(b("pawn_1", 0.35, 0.3, "black"), b("pawn_2", 0.35, 0.0, "black"), b("pawn_3", 0.35, -0.3, "black"),
          b("board_1", 0.7, 0.25, receptacle=True), b("box_1", 0.7, -0.25), user=True),
  out=["pawn_3", "board_1", "pawn_1", "box_1"], note="the user's left is -y: pawn_3 first, then their rightmost, pawn_1")

sec(H, "frame-conflict", "board-games")
I("the meeple on my right, from the robot's point of view", pick(O("meeple"), af=["rightmost"],
                                                                  conflict=("user", "robot")),
  scene=S(b("meeple_1", 0.5, 0.2, "red"), b("meeple_2", 0.5, -0.2, "red"), user=True),
  out=["defer"], note="'my right' and 'the robot's point of view' contradict")

sec(H, "pronoun", "board-games")
I("grab the timer and put it by the board", put(O("timer"), near(O("board"))),
  scene=S(b("timer_1", 0.35, 0.2), b("hourglass_1", 0.35, -0.15), b("board_1", 0.65, 0.0, receptacle=True)),
  out=["timer_1", "board_1"], note="'it' = the held timer")

sec(H, "verb", "board-games")
I("Move the rulebook to the shelf", put(O("rulebook"), on(O("shelf"))),
  scene=S(b("rulebook_1", 0.35, 0.0), b("shelf_1", 0.7, 0.0, z=0.01, size=(0.4, 0.35, 0.02), receptacle=True)),
  out=["rulebook_1", "shelf_1"], note="move X to a support = put on")

sec(H, "verb-unsupported", "board-games")
I("roll the dice", err=True,
  scene=S(b("die_1", 0.45, 0.1, "white"), b("die_2", 0.45, -0.1, "white")), out=["defer"],
  note="rolling is no pick or place")
I("put the cards in the box and then shuffle them",
  put(O("card", n="all"), in_(O("box"))), top=["shuffle them"],
  scene=S(b("card_1", 0.35, 0.15), b("card_2", 0.35, -0.1), b("box_1", 0.65, 0.0)),
  out=[["card_1", "card_2"], "box_1", ["card_1", "card_2"], "box_1"],
  note="the shuffle after the put is unsupported: a top-level span; the put does not depend on it and executes")

sec(H, "politeness", "board-games")
I("if you could pass me the dice tray that'd be great", pick(O("dice tray")),
  scene=S(b("dice-tray_1", 0.5, 0.0), b("game-box_1", 0.4, 0.3), b("score-pad_1", 0.4, -0.3)),
  out=["dice-tray_1"], note="an indirect request frame, consumed")

sec(H, "typo", "board-games")
I("grab the yelow pawn", pick(O("pawn", "yellow")),
  scene=S(b("pawn_1", 0.45, 0.15, "yellow"), b("pawn_2", 0.45, -0.15, "green")),
  out=["pawn_1"], note="spelling corrected")

sec(H, "unparsed", "board-games")
I("the card with the dragon on it", pick(O("card"), un=["dragon on it"]),
  scene=S(b("card_1", 0.5, 0.2), b("card_2", 0.5, -0.2)),
  out=["defer"], note="a picture on the card has no slot: reported")

# ================================================================ garage-sale

sec(H, "plain", "garage-sale")
I("Can I have the teapot?", pick(O("teapot")),
  scene=S(b("teapot_1", 0.5, 0.1, "white"), b("teacup_1", 0.4, -0.2), b("saucer_1", 0.6, -0.25)),
  out=["teapot_1"], note="an indirect request = pick; one teapot")
I("grab the cash box", pick(O("cash box")),
  scene=S(b("cash-box_1", 0.5, 0.0), b("cash-box_2", 0.4, 0.3), b("shoebox_1", 0.4, -0.3)),
  out=["defer"], note="two cash boxes, nothing said to choose: ambiguous")
I("put the snow globe in the shoebox", put(O("snow globe"), in_(O("shoebox"))),
  scene=S(b("snow-globe_1", 0.35, 0.2), b("shoebox_1", 0.65, -0.1, receptacle=True), b("music-box_1", 0.35, -0.2)),
  out=["snow-globe_1", "shoebox_1"], note="the globe fits the shoebox")

sec(H, "ordinal", "garage-sale")
I("the second lamp from my left", pick(O("lamp"), af=[("leftmost", 2)], cue="user"),
  scene=S(*[b(f"lamp_{i + 1}", 0.55, 0.3 - 0.2 * i) for i in range(4)]),
  out=["lamp_3"], note="no user posed: 'my left' reads in the external camera, whose left is -y: lamp_4, then lamp_3")

sec(H, "superlative", "garage-sale")
I("the mug farthest from you", pick(O("mug"), af=["backmost"], cue="robot"),
  scene=S(*col("mug", 3, y=0.1, x0=0.3, dx=0.2, colors=["white", "white", "white"])),
  out=["mug_3"], note="farthest from the robot = its backmost (largest x)")

sec(H, "middle", "garage-sale")
I("that middle candle holder", pick(O("candle holder"), af=["middle"]),
  scene=S(b("candle-holder_1", 0.5, 0.25), b("candle-holder_2", 0.5, 0.0), b("candle-holder_3", 0.5, -0.25)),
  out=["candle-holder_2"], note="three in a row: the middle one in every frame")

sec(H, "negation", "garage-sale")
I("the vase, but not the green one", pick(O("vase", ex=[X("green")])),
  scene=S(b("vase_1", 0.45, 0.2, "green"), b("vase_2", 0.45, -0.15, "white")),
  out=["vase_2"], note="the green vase is excluded")
I("the picture frame that isn't cracked", pick(O("picture frame"), un=["cracked"]),
  scene=S(b("picture-frame_1", 0.45, 0.2), b("picture-frame_2", 0.45, -0.2)),
  out=["defer"], note="a negated condition word: the modifier is reported, the pick clarifies")

sec(H, "exclusion", "garage-sale")
I("any book but the cookbook", pick(O("book", ex=[O("cookbook")])),
  scene=S(b("book_1", 0.45, 0.2), b("cookbook_1", 0.45, -0.15)),
  out=["book_1"], note="the one book that is not the cookbook")

sec(H, "other", "garage-sale")
I("put the brass candlestick in the box and the other candlestick on the shelf",
  put(O("candlestick", m="metal"), in_(O("box"))), put(O("candlestick", other=True), on(O("shelf"))),
  scene=S(b("candlestick_1", 0.35, 0.2, material="metal"), b("candlestick_2", 0.35, -0.1, material="wood"),
          b("box_1", 0.7, 0.25), b("shelf_1", 0.7, -0.25, z=0.01, receptacle=True)),
  out=["candlestick_1", "box_1", "candlestick_2", "shelf_1"], note="brass = metal; the other one is the wooden one")

sec(H, "correction", "garage-sale")
I("the ceramic owl, I mean the glass owl", pick(O("owl", m="glass")),
  scene=S(b("owl_1", 0.45, 0.2, material="ceramic"), b("owl_2", 0.45, -0.15, material="glass")),
  out=["owl_2"], note="the correction replaces ceramic by glass")

sec(H, "coordination", "garage-sale")
I("put the teacup and the saucer in the shoebox",
  put(O("teacup"), in_(O("shoebox"))), put(O("saucer"), in_(O("shoebox"))),
  scene=S(b("teacup_1", 0.35, 0.25), b("saucer_1", 0.35, -0.05), b("shoebox_1", 0.65, 0.0, receptacle=True)),
  out=["teacup_1", "shoebox_1", "saucer_1", "shoebox_1"], note="both fit the shoebox")

sec(H, "plural", "garage-sale")
I("put all the paperbacks in the crate", put(O("paperback", n="all"), in_(O("crate"))),
  scene=S(b("paperback_1", 0.35, 0.25), b("paperback_2", 0.35, 0.0), b("paperback_3", 0.35, -0.25),
          b("crate_1", 0.7, 0.0, receptacle=True), b("cookbook_1", 0.55, 0.35)),
  out=[["paperback_1", "paperback_2", "paperback_3"], "crate_1"] * 3, note="three paperbacks, each into the crate")

sec(H, "ellipsis", "garage-sale")
I("put the snow globe on the shelf and the music box beside it",
  put(O("snow globe"), on(O("shelf"))), put(O("music box"), nxt(DEST)),
  scene=S(b("snow-globe_1", 0.35, 0.2), b("music-box_1", 0.35, -0.1), b("shelf_1", 0.7, 0.0, z=0.01,
          receptacle=True)),
  out=["snow-globe_1", "shelf_1", "music-box_1", "shelf_1"], note="'beside it' = next to the shelf just used")

sec(H, "relation", "garage-sale")
I("the figurine on the left of the teapot", pick(O("figurine"), left(O("teapot"))),
  scene=S(b("teapot_1", 0.5, 0.0), b("figurine_1", 0.5, 0.2), b("figurine_2", 0.5, -0.2), cam=False),
  out=["figurine_1"], note="robot frame only: left = +y")
I("the mug on the cookbook", pick(O("mug"), on(O("cookbook"))),
  scene=S(b("cookbook_1", 0.6, 0.15), b("mug_1", 0.6, 0.15, "blue", z=0.08), b("mug_2", 0.4, -0.2, "blue")),
  out=["mug_1"], note="mug_1 stands on the cookbook")

sec(H, "region", "garage-sale")
I("stick the price gun on the back left corner of the table", put(O("price gun"), on(T("back_left"))),
  scene=S(table(), b("price-gun_1", 0.35, -0.2), b("cash-box_1", 0.35, 0.3), cam=False),
  out=["price-gun_1", "table_1"], note="the robot's back left quadrant")

sec(H, "part", "garage-sale")
I("put the ring in the jewellery box's bottom tray",
  put(O("ring"), in_(O("tray", part="bottom tray", of=O("jewellery box")))),
  scene=S(b("jewellery-box_1", 0.65, 0.1, graspable=False),
          b("tray_top", 0.65, 0.1, cat="tray", z=0.08, part_of="jewellery-box_1", part="top tray",
            receptacle=True, graspable=False),
          b("tray_bottom", 0.65, 0.1, cat="tray", z=0.03, part_of="jewellery-box_1", part="bottom tray",
            receptacle=True, graspable=False),
          b("ring_1", 0.35, -0.15, "gold")),
  out=["ring_1", "tray_bottom"], note="the box declares a top and a bottom tray")

sec(H, "multiword", "garage-sale")
I("hand over the lava lamp", pick(O("lava lamp")),
  scene=S(b("lava-lamp_1", 0.5, 0.2), b("desk-lamp_1", 0.5, -0.2)),
  out=["lava-lamp_1"], note="a lava lamp and a desk lamp: the compound names one")
I("grab the salt and pepper set", pick(O("salt and pepper set")),
  scene=S(b("salt-and-pepper-set_1", 0.45, 0.15), b("teapot_1", 0.45, -0.2)),
  out=["salt-and-pepper-set_1"], note="one object sold as a set: a multi-word name, not two objects")

sec(H, "attribute", "garage-sale")
I("the blue jug", pick(O("jug", "blue")),
  scene=S(b("jug_1", 0.45, 0.25, "white"), b("jug_2", 0.45, 0.0, "blue"), b("jug_3", 0.45, -0.25, "brown")),
  out=["jug_2"], note="one blue jug among three")

sec(H, "comparative", "garage-sale")
I("the taller of the two lamps", pick(O("lamp"), af=["tallest"]),
  scene=S(b("lamp_1", 0.45, 0.22, size=(0.15, 0.15, 0.5)), b("lamp_2", 0.45, -0.2)),
  out=["lamp_1"], note="50 cm against 35 cm")

sec(H, "cue-scope", "garage-sale")
I("as you see it, the leftmost lamp goes in the box, and the rightmost lamp on the shelf",
  put(O("lamp"), in_(O("box")), af=["leftmost"], cue="robot"),
  put(O("lamp"), on(O("shelf")), af=["rightmost"], cue="robot"),
  scene=S(b("lamp_1", 0.35, 0.25), b("lamp_2", 0.35, -0.25), b("box_1", 0.7, 0.25),
          b("shelf_1", 0.7, -0.25, z=0.01, receptacle=True)),
  out=["lamp_1", "box_1", "lamp_2", "shelf_1"], note="'as you see it' = the robot's view, for both puts")

sec(H, "frame-conflict", "garage-sale")
I("grab the vase on your left, as I look at it", pick(O("vase"), af=["leftmost"], conflict=("robot", "user")),
  scene=S(b("vase_1", 0.5, 0.25, "white"), b("vase_2", 0.5, -0.25, "white"), user=True),
  out=["defer"], note="'your left' and 'as I look at it' name two views")

sec(H, "pronoun", "garage-sale")
I("That jug? Pop it in the box for me", put(O("jug"), in_(O("box"))),
  scene=S(b("jug_1", 0.35, 0.15, "white"), b("box_1", 0.65, -0.1), b("teapot_1", 0.35, -0.25)),
  out=["jug_1", "box_1"], note="the fronted phrase is what 'it' names; one jug")

sec(H, "verb", "garage-sale")
I("lift the toaster", pick(O("toaster")),
  scene=S(b("toaster_1", 0.5, 0.1, "silver"), b("radio_1", 0.45, -0.25)),
  out=["toaster_1"], note="lift X = pick X")
I("stack the saucer on the biscuit tin", put(O("saucer"), on(O("biscuit tin"))),
  scene=S(b("saucer_1", 0.35, 0.15), b("biscuit-tin_1", 0.65, -0.1, receptacle=True), b("teacup_1", 0.35, -0.2)),
  out=["saucer_1", "biscuit-tin_1"], note="stack X on Y = put on; the tin's lid carries the saucer")

sec(H, "verb-unsupported", "garage-sale")
I("plug in the lamp and see if it works", err=True,
  scene=S(b("lamp_1", 0.5, 0.0)), out=["defer"], note="nothing to pick or place")

sec(H, "politeness", "garage-sale")
I("oh would you be a sweetie and pass me the cash box", pick(O("cash box")),
  scene=S(b("cash-box_1", 0.5, 0.05), b("shoebox_1", 0.4, -0.3)),
  out=["cash-box_1"], note="request frame consumed")

sec(H, "typo", "garage-sale")
I("the silvr teapot", pick(O("teapot", "silver")),
  scene=S(b("teapot_1", 0.45, 0.2, "silver"), b("teapot_2", 0.45, -0.15, "white")),
  out=["teapot_1"], note="spelling corrected")

sec(H, "unparsed", "garage-sale")
I("the two dollar vase", pick(O("vase"), un=["two dollar"]),
  scene=S(b("vase_1", 0.45, 0.2, "white"), b("vase_2", 0.45, -0.2, "white")),
  out=["defer"], note="a price is a measurement: reported, not a count")
I("the vintage radio", pick(O("radio"), un=["vintage"]),
  scene=S(b("radio_1", 0.45, 0.2), b("radio_2", 0.45, -0.2)),
  out=["defer"], note="an age word has no slot")

# ================================================================ more plain requests (both voices)

sec(H, "plain", "board-games")
I("put the meeple on the board", put(O("meeple"), on(O("board"))),
  scene=S(b("meeple_1", 0.35, 0.2, "blue"), b("pawn_1", 0.35, -0.15, "blue"), b("board_1", 0.65, 0.0,
          receptacle=True)),
  out=["meeple_1", "board_1"], note="one meeple; the pawn is another piece")
I("grab the game box", pick(O("game box")),
  scene=S(b("game-box_1", 0.5, 0.1), b("rulebook_1", 0.4, -0.3)),
  out=["game-box_1"], note="one game box")

sec(H, "plain", "garage-sale")
I("put the mug in the crate", put(O("mug"), in_(O("crate"))),
  scene=S(b("mug_1", 0.35, 0.2, "yellow"), b("teacup_1", 0.35, -0.1), b("crate_1", 0.7, 0.22, receptacle=True),
          b("crate_2", 0.7, -0.22, receptacle=True)),
  out=["mug_1", "defer"], note="one mug, but two identical crates: the place is ambiguous")
I("hand me the picture frame", pick(O("picture frame")),
  scene=S(b("picture-frame_1", 0.5, 0.15), b("mirror_1", 0.5, -0.2)),
  out=["picture-frame_1"], note="one picture frame beside a mirror")
