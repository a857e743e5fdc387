"""heldout9, part F (author F15, ids 101-199 of each class): ``non-native-5`` (a learner's
English with L1 transfer: adjectives after the noun, "more big" / "more near", object-first
and verb-final order, "what is" relatives, "X of wood", plural and preposition slips,
"you can ...?" requests) and ``busy-parent`` (a parent talking to the robot while doing
something else: short, broken off and restarted, pronouns, "hang on", asides to a child).
Conventions: ``items_heldout9_d.py``'s docstring.
"""

from build import I, sec
from kit import *
from items_heldout9_d import b, line, table

H = "heldout9"
N = "non-native-5"
P = "busy-parent"

SZ_BIB = (0.2, 0.2, 0.01)

# ============================================================================= non-native-5
sec(H, "attribute", N, first=101)
I("Take the cup red, not the cup blue.",
  pick(O("cup", c="red", ex=[O("cup", "blue")])),
  scene=S(b("cup_1", 0.5, 0.2, "red"), b("cup_2", 0.5, -0.1, "blue")), out=["cup_1"],
  note="adjective after the noun (L1 order); the excluded phrase keeps its noun")
I("Give me please the bottle green small.",
  pick(O("bottle", c="green", s="small")),
  scene=S(b("bottle_1", 0.5, 0.3, "green", size=(0.05, 0.05, 0.14), size_attr="small"),
          b("bottle_2", 0.5, 0.0, "green", size=(0.09, 0.09, 0.3), size_attr="large"),
          b("bottle_3", 0.5, -0.3, "red", size=(0.05, 0.05, 0.14), size_attr="small")),
  out=["bottle_1"], note="two postposed adjectives; only bottle_1 is green and small")

sec(H, "ordinal", N, first=101)
I("Take the second from left bottle.",
  pick(O("bottle"), af=[("leftmost", 2)]),
  scene=S(*line("bottle", 4), cam=False), out=["bottle_2"], note="ordinal before the noun; robot frame only")
I("The third glass from right side, this one take.",
  pick(O("glass"), af=[("rightmost", 3)]),
  scene=S(*line("glass", 4), cam=False), out=["glass_2"],
  note="verb-final order; 'this one' restates the glass; third from the right of four = glass_2")

sec(H, "superlative", N, first=101)
I("Bring me the bowl which is more near to you.",
  pick(O("bowl"), af=["frontmost"], cue="robot"),
  scene=S(b("bowl_1", 0.3, 0.1), b("bowl_2", 0.5, 0.1), b("bowl_3", 0.7, -0.1)), out=["bowl_1"],
  note="'more near to you' without 'than' = closest to you: frontmost, robot cue")
I("Take the more big box.",
  pick(O("box"), af=["largest"]),
  scene=S(b("box_1", 0.5, 0.2, size=(0.1, 0.07, 0.08)), b("box_2", 0.5, -0.15, size=(0.2, 0.15, 0.2))),
  out=["box_2"], note="'more big' without 'than' = largest")

sec(H, "comparative", N, first=101)
I("Take the jar which is more tall than the bottle.",
  pick(O("jar"), A("taller_than", O("bottle"))),
  scene=S(b("bottle_1", 0.5, 0.0, size=(0.06, 0.06, 0.15)), b("jar_1", 0.5, 0.25, size=(0.08, 0.08, 0.25)),
          b("jar_2", 0.5, -0.25, size=(0.08, 0.08, 0.08))),
  out=["jar_1"], note="'more tall than' = taller_than; jar_1 0.25 m over the 0.15 m bottle, jar_2 0.08 m")

sec(H, "negation", N, first=101)
I("Don't take the spoon of metal, take the spoon of wood.",
  pick(O("spoon", m="wood", ex=[O("spoon", m="metal")])),
  scene=S(b("spoon_1", 0.5, 0.2, material="metal"), b("spoon_2", 0.5, -0.1, material="wood")), out=["spoon_2"],
  note="'X of wood' = wooden X; the negated first phrase is an exclusion of the same request")
I("The apple what is not in basket, please give me.",
  pick(O("apple"), in_(O("basket"), neg=True)),
  scene=S(b("basket_1", 0.6, 0.2), b("apple_1", 0.6, 0.2, "red", z=0.05), b("apple_2", 0.4, -0.2, "red")),
  out=["apple_2"], note="'what is not in' = that is not in (negated anchor); apple_1 lies in the basket")

sec(H, "plural", N, first=101)
I("Put the two apple in the basket.",
  put(O("apple", n=2), in_(O("basket"))),
  scene=S(b("apple_1", 0.4, 0.25, "red"), b("apple_2", 0.4, 0.05, "green"), b("orange_1", 0.4, -0.15, "orange"),
          b("basket_1", 0.7, -0.2)),
  out=[["apple_1", "apple_2"], "basket_1", ["apple_1", "apple_2"], "basket_1"],
  note="plural slip 'two apple' = count 2; exactly two apples")
I("Take all block blue and put in box.",
  put(O("block", c="blue", n="all"), in_(O("box"))),
  scene=S(b("block_1", 0.4, 0.3, "blue"), b("block_2", 0.4, 0.1, "red"), b("block_3", 0.4, -0.1, "blue"),
          b("box_1", 0.7, -0.2, size=(0.2, 0.15, 0.12))),
  out=[["block_1", "block_3"], "box_1", ["block_1", "block_3"], "box_1"],
  note="'all block blue' = every blue block (count all); two blue blocks, one pair each")

sec(H, "coordination", N, first=101)
I("Put the fork and also the knife to the tray.",
  put(O("fork"), on(O("tray"))), put(O("knife"), on(O("tray"))),
  scene=S(b("fork_1", 0.4, 0.25), b("knife_1", 0.4, 0.05), b("spoon_1", 0.4, -0.15), b("tray_1", 0.7, -0.2)),
  out=["fork_1", "tray_1", "knife_1", "tray_1"], note="'to' a support = on; the shared destination on each place")

sec(H, "ellipsis", N, first=101)
I("First the spoon you put in the mug, after also the fork.",
  put(O("spoon"), in_(O("mug"))), put(O("fork"), in_(DEST)),
  scene=S(b("spoon_1", 0.4, 0.25), b("fork_1", 0.4, 0.05), b("knife_1", 0.4, -0.15), b("mug_1", 0.7, -0.2)),
  out=["spoon_1", "mug_1", "fork_1", "mug_1"], note="object-first order; 'after also the fork' = the fork too")

sec(H, "pronoun", N, first=101)
I("Take the teapot and put him on the table center.",
  put(O("teapot"), on(T("center"))),
  scene=S(table(), b("teapot_1", 0.3, 0.35), b("kettle_1", 0.7, -0.35, size=(0.18, 0.15, 0.2))),
  out=["teapot_1", "table_1"], note="'him' for an object = it; a region destination (frame-free centre)")

sec(H, "verb", N, first=101)
I("Make the banana go inside the basket.",
  put(O("banana"), in_(O("basket"))),
  scene=S(b("banana_1", 0.4, 0.2), b("apple_1", 0.4, -0.05, "red"), b("basket_1", 0.7, -0.2)),
  out=["banana_1", "basket_1"], note="causative 'make X go inside Y' = put X in Y")
I("Please you take the lemon and you leave it on the plate.",
  put(O("lemon"), on(O("plate"))),
  scene=S(b("lemon_1", 0.4, 0.2, "yellow"), b("orange_1", 0.4, -0.05, "orange"), b("plate_1", 0.7, -0.2)),
  out=["lemon_1", "plate_1"], note="'leave it on Y' after the pick = place it on Y; 'you' subjects of a learner")

sec(H, "typo", N, first=101)
I("Take the yelow bannana.",
  pick(O("banana", c="yellow")),
  scene=S(b("banana_1", 0.5, 0.2, "green"), b("banana_2", 0.5, -0.1, "yellow")), out=["banana_2"],
  note="spelling slips corrected: yellow banana")

sec(H, "relation", N, first=101)
I("The cup is near of the bottle, this one give me.",
  pick(O("cup"), near(O("bottle"))),
  scene=S(b("bottle_1", 0.5, 0.25), b("cup_1", 0.5, 0.12), b("cup_2", 0.5, -0.3)), out=["cup_1"],
  note="'near of' = near; object-first with 'give me' at the end = pick; cup_1 stands by the bottle")
I("Take the book what is under of the magazine.",
  pick(O("book"), under(O("magazine"))),
  scene=S(b("book_1", 0.5, 0.2), b("magazine_1", 0.5, 0.2, z=0.035, size=(0.22, 0.16, 0.01)), b("book_2", 0.5, -0.15)),
  out=["book_1"], note="'under of' = under; the magazine lies on book_1")

sec(H, "region", N, first=101)
I("Put the bottle in the left part of the table.",
  put(O("bottle"), on(T("left"))),
  scene=S(table(), b("bottle_1", 0.45, -0.3), b("can_1", 0.45, -0.1), cam=False),
  out=["bottle_1", "table_1"], note="'left part of the table' = the left side: a region destination, 'on' (robot frame)")

sec(H, "correction", N, first=101)
I("Take the glass blue... no, sorry, I want say the green.",
  pick(O("glass", c="green")),
  scene=S(b("glass_1", 0.5, 0.2, "blue"), b("glass_2", 0.5, -0.1, "green")), out=["glass_2"],
  note="self-correction: the green glass (noun from the retracted phrase); 'I want say' marks the restatement")

sec(H, "politeness", N, first=101)
I("Excuse me, you can give me the salt shaker please?",
  pick(O("salt shaker")),
  scene=S(b("salt-shaker_1", 0.5, 0.1), b("pepper-shaker_1", 0.5, -0.1)), out=["salt-shaker_1"],
  note="'excuse me', a learner's 'you can ...?' and 'please' consumed")

sec(H, "middle", N, first=101)
I("I need the candle of middle, the white one.",
  pick(O("candle", c="white"), af=["middle"]),
  scene=S(*line("candle", 3, colors=["white", "white", "white"]), cam=False), out=["candle_2"],
  note="'the X of middle' = middle; all three candles white, candle_2 in the middle")

sec(H, "unparsed", N, first=101)
I("Take the cup with the broken handle.",
  pick(O("cup"), un=["broken handle"]),
  scene=S(*line("cup", 2, dy=-0.3)), out=["defer"], note="a condition of a part: reported, defers")

sec(H, "cue-scope", N, first=101)
I("From my side, take the mug of the left and put on the plate.",
  put(O("mug"), on(O("plate")), af=["leftmost"], cue="user"),
  scene=S(*line("mug", 3, x=0.4), b("plate_1", 0.7, 0.0), user=True), out=["mug_3", "plate_1"],
  note="sentence cue 'from my side' = user on both primitives; the user across the table has left = -y: mug_3")

sec(H, "exclusion", N, first=101)
I("Take every marker except of the black one.",
  pick(O("marker", n="all", ex=[X("black")])),
  scene=S(b("marker_1", 0.5, 0.2, "black"), b("marker_2", 0.5, 0.0, "red"), b("marker_3", 0.5, -0.2, "blue")),
  out=[["marker_2", "marker_3"], "defer"],
  note="'except of' = except; a plural pick with nothing placed: the first member, then the second pick defers")

sec(H, "plain", N, first=101)
I("Give me the scissor.",
  pick(O("scissors")),
  scene=S(b("scissors_1", 0.5, 0.1), b("knife_1", 0.5, -0.2)), out=["scissors_1"], note="'scissor' = scissors")
I("Put the orange in bowl.",
  put(O("orange"), in_(O("bowl"))),
  scene=S(b("orange_1", 0.4, 0.2, "orange"), b("lemon_1", 0.4, 0.0, "yellow"), b("bowl_1", 0.7, -0.2)),
  out=["orange_1", "bowl_1"], note="article drop")

# ============================================================================= busy-parent
sec(H, "pronoun", P, first=101)
I("grab the sippy cup, the blue one, and stick it in the sink",
  put(O("sippy cup", c="blue"), in_(O("sink"))),
  scene=S(b("sippy-cup_1", 0.4, 0.25, "blue"), b("sippy-cup_2", 0.4, 0.05, "pink"),
          b("sink_1", 0.7, -0.2, size=(0.4, 0.35, 0.15))),
  out=["sippy-cup_1", "sink_1"], note="restated head adds the colour; 'it' = the cup; 'stick X in Y' = put")
I("the one you've got, just drop it in the basket",
  place(HELD, in_(O("basket"))),
  scene=S(b("rattle_1", 0.3, 0.0, z=0.4), b("rattle_2", 0.5, 0.25), b("basket_1", 0.65, -0.2), held="rattle_1"),
  out=["basket_1"], note="the held object: only a place")

sec(H, "correction", P, first=101)
I("hand me the rattle. no wait, the teething ring",
  pick(O("teething ring")),
  scene=S(b("rattle_1", 0.5, 0.2), b("teething-ring_1", 0.5, -0.1)), out=["teething-ring_1"],
  note="'no wait' retracts the rattle")
I("the cup by the high chair, ugh, no, the one next to the fruit bowl",
  pick(O("cup"), nxt(O("fruit bowl"))),
  scene=S(b("high-chair_1", 0.8, 0.35, size=(0.4, 0.4, 0.6)), b("cup_1", 0.55, 0.35), b("fruit-bowl_1", 0.45, -0.2),
          b("cup_2", 0.45, -0.04)),
  out=["cup_2"], note="'ugh, no' corrects the whole phrase; the elided noun is cup; cup_2 stands by the fruit bowl")

sec(H, "ellipsis", P, first=101)
I("put the spoon in the bowl - same with the fork",
  put(O("spoon"), in_(O("bowl"))), put(O("fork"), in_(DEST)),
  scene=S(b("spoon_1", 0.4, 0.25), b("fork_1", 0.4, 0.05), b("bowl_1", 0.7, -0.2, size=(0.2, 0.2, 0.08))),
  out=["spoon_1", "bowl_1", "fork_1", "bowl_1"], note="'same with X' after a put = X too")

sec(H, "plain", P, first=101)
I("put the - hang on - put the cereal bowl on the tray",
  put(O("cereal bowl"), on(O("tray"))),
  scene=S(b("cereal-bowl_1", 0.4, 0.2), b("plate_1", 0.4, -0.1), b("tray_1", 0.7, -0.25)),
  out=["cereal-bowl_1", "tray_1"], note="broken off and restarted: the restarted request holds; 'hang on' a filler")
I("can you grab the juice box real quick",
  pick(O("juice box")),
  scene=S(b("juice-box_1", 0.5, 0.1), b("milk_1", 0.5, -0.15)), out=["juice-box_1"],
  note="'real quick' is a manner filler")
I("just grab the lunchbox",
  pick(O("lunchbox")),
  scene=S(b("lunchbox_1", 0.5, 0.1, size=(0.22, 0.16, 0.08)), b("bag_1", 0.5, -0.2, size=(0.3, 0.15, 0.25))),
  out=["lunchbox_1"], note="one lunchbox")

sec(H, "plural", P, first=101)
I("both bottles on the drying rack please",
  put(O("bottle", n=2), on(O("drying rack"))),
  scene=S(b("bottle_1", 0.4, 0.25), b("bottle_2", 0.4, 0.05), b("drying-rack_1", 0.7, -0.2, size=(0.3, 0.25, 0.1),
          receptacle=True)),
  out=[["bottle_1", "bottle_2"], "drying-rack_1", ["bottle_1", "bottle_2"], "drying-rack_1"],
  note="a terse put with no verb; exactly two bottles")
I("every toy car goes in the toy bin",
  put(O("toy car", n="all"), in_(O("toy bin"))),
  scene=S(b("toy-car_1", 0.35, 0.3, "red"), b("toy-car_2", 0.35, 0.1, "blue"), b("ball_1", 0.35, -0.1),
          b("toy-bin_1", 0.7, -0.2, size=(0.3, 0.25, 0.2), receptacle=True)),
  out=[["toy-car_1", "toy-car_2"], "toy-bin_1", ["toy-car_1", "toy-car_2"], "toy-bin_1"],
  note="'every X' = count all; 'X goes in Y' = put")

sec(H, "other", P, first=101)
I("put the green cup in the sink and, um, the other cup on the tray",
  put(O("cup", c="green"), in_(O("sink"))), put(O("cup", other=True), on(O("tray"))),
  scene=S(b("cup_1", 0.35, 0.3, "green"), b("cup_2", 0.35, 0.1, "white"), b("sink_1", 0.7, 0.2, size=(0.4, 0.35, 0.15)),
          b("tray_1", 0.7, -0.3)),
  out=["cup_1", "sink_1", "cup_2", "tray_1"], note="two cups; 'the other cup' = not the green one just put away")

sec(H, "verb-unsupported", P, first=101)
I("wipe that up would you", err=True, note="wiping is no supported action; nothing else asked")
I("put the plate in the sink and run the water",
  put(O("plate"), in_(O("sink"))), top=["run the water"],
  scene=S(b("plate_1", 0.4, 0.2), b("bowl_1", 0.4, -0.05), b("sink_1", 0.7, -0.2, size=(0.4, 0.35, 0.15))),
  out=["plate_1", "sink_1"], note="the trailing unsupported step is a top-level span; the put stands alone")

sec(H, "unparsed", P, first=101)
I("the spoon he was chewing on, put it in the sink",
  put(O("spoon"), in_(O("sink")), un=["chewing on"]),
  scene=S(b("spoon_1", 0.4, 0.2), b("spoon_2", 0.4, -0.05), b("sink_1", 0.7, -0.2, size=(0.4, 0.35, 0.15))),
  out=["defer"], note="what the child did earlier is a relative clause the program cannot carry: reported, defers")

sec(H, "coordination", P, first=101)
I("bib and spoon in the drawer, thanks",
  put(O("bib"), in_(O("drawer"))), put(O("spoon"), in_(O("drawer"))),
  scene=S(b("bib_1", 0.35, 0.25, size=SZ_BIB), b("spoon_1", 0.35, -0.05), b("drawer_1", 0.75, -0.1, size=(0.28, 0.3, 0.1))),
  out=["bib_1", "drawer_1", "spoon_1", "drawer_1"], note="a terse coordinated put; 'thanks' consumed")

sec(H, "politeness", P, first=101)
I("be a love and pass me the burp cloth",
  pick(O("burp cloth")),
  scene=S(b("burp-cloth_1", 0.5, 0.15, size=(0.25, 0.15, 0.01)), b("bib_1", 0.5, -0.2, size=SZ_BIB)),
  out=["burp-cloth_1"], note="'be a love and' consumed; 'pass me' = pick")

sec(H, "attribute", P, first=101)
I("the small plate, the little one",
  pick(O("plate", s="small")),
  scene=S(b("plate_1", 0.5, 0.25, size=(0.15, 0.15, 0.02), size_attr="small"),
          b("plate_2", 0.5, -0.15, size=(0.27, 0.27, 0.02), size_attr="large")),
  out=["plate_1"], note="restated head 'the little one' = the same size word")

sec(H, "superlative", P, first=101)
I("get the bottle, the one closest to you",
  pick(O("bottle"), af=["frontmost"], cue="robot"),
  scene=S(b("bottle_1", 0.3, -0.1), b("bottle_2", 0.55, 0.1), b("bottle_3", 0.75, -0.2)), out=["bottle_1"],
  note="restated head; 'closest to you' = frontmost with the robot cue")

sec(H, "cue-scope", P, first=101)
I("the crayon box on my left, grab that",
  pick(O("crayon box"), af=["leftmost"], cue="user"),
  scene=S(b("crayon-box_1", 0.5, 0.25, size=(0.12, 0.08, 0.03)), b("crayon-box_2", 0.5, -0.2, size=(0.12, 0.08, 0.03)),
          user=True),
  out=["crayon-box_2"], note="'my left' = user cue; the user across the table has left = -y")

sec(H, "verb", P, first=101)
I("pop the snack cup in the bag",
  put(O("snack cup"), in_(O("bag"))),
  scene=S(b("snack-cup_1", 0.4, 0.2), b("juice-box_1", 0.4, -0.05), b("bag_1", 0.7, -0.2, size=(0.3, 0.15, 0.25))),
  out=["snack-cup_1", "bag_1"], note="'pop X in Y' = put")

sec(H, "middle", P, first=101)
I("the middle plate. the one in the middle",
  pick(O("plate"), af=["middle"]),
  scene=S(*line("plate", 3, dy=-0.25), cam=False), out=["plate_2"], note="restated: the middle plate of three")

# ============================================================================= more plain / frame-conflict
sec(H, "plain", N, first=101)
I("Give me the remote control, please.",
  pick(O("remote control")),
  scene=S(b("remote-control_1", 0.5, 0.1, size=(0.18, 0.05, 0.02)), b("key_1", 0.5, -0.2, size=(0.06, 0.02, 0.005))), out=["remote-control_1"],
  note="one remote control")
I("You can put the book on the shelf?",
  put(O("book"), on(O("shelf"))),
  scene=S(b("book_1", 0.4, 0.2), b("pen_1", 0.4, -0.05, size=(0.14, 0.015, 0.015)),
          b("shelf_1", 0.75, -0.2, size=(0.4, 0.25, 0.02), receptacle=True)),
  out=["book_1", "shelf_1"], note="a learner's 'you can ...?' request")

sec(H, "frame-conflict", N, first=101)
I("Take the cup of the left, left of me and left of you.",
  pick(O("cup"), af=["leftmost"], conflict=("user", "robot")),
  scene=S(*line("cup", 3), user=True), out=["defer"],
  note="two viewpoints stated together for one 'left': frame conflict, clarify the frame")

sec(H, "plain", P, first=101)
I("pass me the wipes packet",
  pick(O("wipes packet")),
  scene=S(b("wipes-packet_1", 0.5, 0.1, size=(0.2, 0.12, 0.04)), b("bib_1", 0.5, -0.2, size=SZ_BIB)),
  out=["wipes-packet_1"], note="'pass me' = pick; one wipes packet")
I("ok, the banana. give me the banana",
  pick(O("banana")),
  scene=S(b("banana_1", 0.5, 0.1), b("apple_1", 0.5, -0.15, "red")), out=["banana_1"],
  note="a bare repeat of the noun names the same object: one pick")
I("bowl in the sink, please",
  put(O("bowl"), in_(O("sink"))),
  scene=S(b("bowl_1", 0.4, 0.2), b("spoon_1", 0.4, -0.05), b("sink_1", 0.7, -0.2, size=(0.4, 0.35, 0.15))),
  out=["bowl_1", "sink_1"], note="a terse put with no verb")

# ============================================================================= deferring scenes
sec(H, "attribute", N, first=101)
I("Give me the knife of plastic.",
  pick(O("knife", m="plastic")),
  scene=S(b("knife_1", 0.5, 0.2, material="metal"), b("knife_2", 0.5, -0.1, material="metal"), b("fork_1", 0.4, 0.35,
          material="plastic")),
  out=["defer"], note="'X of plastic' = plastic X; both knives are stated metal: missing target (the plastic fork is "
                      "another category)")
sec(H, "plural", N, first=101)
I("Take the three glass and put on tray.",
  put(O("glass", n=3), on(O("tray"))),
  scene=S(b("glass_1", 0.35, 0.25), b("glass_2", 0.35, 0.05), b("tray_1", 0.7, -0.2)), out=["defer"],
  note="plural slip 'three glass' = count 3; the scene holds two glasses: the count does not match")
sec(H, "plain", P, first=101)
I("pass me his bottle, would you",
  pick(O("bottle")),
  scene=S(b("bottle_1", 0.5, 0.2, "white"), b("bottle_2", 0.5, -0.1, "white")), out=["defer"],
  note="a possessive determiner is consumed like 'the'; two identical bottles: ambiguous")
sec(H, "pronoun", P, first=101)
I("ok put it in the bin",
  place(HELD, in_(O("bin"))),
  scene=S(b("bin_1", 0.7, -0.2, size=(0.25, 0.25, 0.3)), b("toy-car_1", 0.4, 0.2)), out=["defer"],
  note="'it' with no earlier phrase = the held object, but the gripper is empty: nothing to place")
sec(H, "attribute", P, first=101)
I("grab the green cup for me",
  pick(O("cup", c="green")),
  scene=S(b("cup_1", 0.5, 0.2, "blue"), b("cup_2", 0.5, -0.1, "pink")), out=["defer"],
  note="no green cup (both colours stated): missing target; 'for me' is the handing over, consumed")
