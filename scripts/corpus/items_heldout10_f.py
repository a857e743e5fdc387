"""heldout10, part F (author F17, ids 101-199): ``non-native-6`` (a learner's English with L1
transfer: article drops, object-first and verb-final order, preposition and plural slips) and
``night-shift`` (a tired worker at the end of a long shift: flat, clipped, sometimes wrong then
corrected). Conventions: the docstring of items_heldout10_d.py."""

from build import I, sec
from kit import *
from items_heldout10_d import R, table

H = "heldout10"
N = "non-native-6"
W = "night-shift"

# ============================================================================= non-native-6
sec(H, "attribute", N, first=101)
I("Please you take cup which is red.",
  pick(O("cup", "red")),
  scene=S(o("cup_1", 0.5, 0.2, "red"), o("cup_2", 0.5, -0.2, "blue"), cam=False), out=["cup_1"],
  note="article drop and 'please you take' = pick; cup_1 is the red one")
I("I want that you put spoon in the cup of colour blue",
  put(O("spoon"), in_(O("cup", "blue"))),
  scene=S(o("spoon_1", 0.35, 0.3), R("cup_1", 0.6, 0.0, "blue"), R("cup_2", 0.6, -0.3, "white"), cam=False),
  out=["spoon_1", "cup_1"], note="learner request frame consumed; 'of colour X' = colour X; the blue cup holds the spoon")
sec(H, "plain", N, first=101)
I("Put apple inside of basket, please.",
  put(O("apple"), in_(O("basket"))),
  scene=S(o("apple_1", 0.35, 0.3, "red"), o("orange_1", 0.35, 0.1), R("basket_1", 0.6, -0.2), cam=False),
  out=["apple_1", "basket_1"], note="article drops; 'inside of' = in")
I("Can you to bring me the scissors?",
  pick(O("scissors")),
  scene=S(o("scissors_1", 0.5, 0.2, "black"), o("stapler_1", 0.5, -0.2), cam=False), out=["scissors_1"],
  note="'can you to' request frame; bring me = pick; scissors is one object")
I("Excuse me, if is possible, you put the ball in the box, thank you very much.",
  put(O("ball"), in_(O("box"))),
  scene=S(o("ball_1", 0.35, 0.3, "red"), R("box_1", 0.6, -0.2, size=(0.2, 0.2, 0.15))), out=["ball_1", "box_1"],
  note="politeness and the learner's request frame consumed; one ball, one box")
I("On the plate please put the cookie which is small.",
  put(O("cookie", s="small"), on(O("plate"))),
  scene=S(o("cookie_1", 0.35, 0.3, size=(0.04, 0.04, 0.01), size_attr="small"),
          o("cookie_2", 0.35, 0.1, size=(0.09, 0.09, 0.01), size_attr="large"), R("plate_1", 0.6, -0.2), cam=False),
  out=["cookie_1", "plate_1"], note="destination-first order; the small cookie")
sec(H, "ordinal", N, first=101)
I("Take the second from left glass.",
  pick(O("glass"), af=[("leftmost", 2)]),
  scene=S(*row("glass", 3), cam=False), out=["glass_2"], note="ordinal before the noun in L1 order; second from the left")
sec(H, "superlative", N, first=101)
I("Give me the more small box.",
  pick(O("box"), af=["smallest"]),
  scene=S(o("box_1", 0.5, 0.25, size=(0.2, 0.15, 0.15)), o("box_2", 0.5, -0.05, size=(0.08, 0.06, 0.06)),
          o("box_3", 0.5, -0.3, size=(0.14, 0.1, 0.1)), cam=False), out=["box_2"], note="'more small' without 'than' = smallest")
I("Take the biggest of apples.",
  pick(O("apple"), af=["largest"]),
  scene=S(o("apple_1", 0.5, 0.2, "red", size=(0.1, 0.1, 0.1)), o("apple_2", 0.5, 0.0, "red", size=(0.07, 0.07, 0.07)),
          o("apple_3", 0.5, -0.2, "green", size=(0.06, 0.06, 0.06)), cam=False), out=["apple_1"],
  note="article drop before the plural set; the largest apple")
sec(H, "relation", N, first=101)
I("Put the mug at the plate which is more near to you.",
  put(O("mug"), on(O("plate")), cue="robot", daf=["frontmost"]),
  scene=S(o("mug_1", 0.35, 0.3, "white"), R("plate_1", 0.35, -0.2), R("plate_2", 0.7, -0.2)),
  out=["mug_1", "plate_1"], note="'at the plate' = on; 'more near to you' = nearest you: frontmost with the robot cue, qualifying the destination")
I("Put knife on the left side from the board.",
  put(O("knife"), left(O("board"))),
  scene=S(o("knife_1", 0.35, -0.3), R("board_1", 0.6, -0.05, size=(0.3, 0.2, 0.02)), cam=False),
  out=["knife_1", "board_1"], note="'on the left side from' = to the left of: placeable left_of the board")
I("Put the pear near of the lamp.",
  put(O("pear"), near(O("lamp"))),
  scene=S(o("pear_1", 0.35, 0.3), o("pear_2", 0.35, 0.05, "green"), R("lamp_1", 0.65, -0.2, size=(0.15, 0.15, 0.35))),
  out=["defer"], note="'near of' = near; two pears and no word between them: the pick is ambiguous, defer")
sec(H, "plural", N, first=101)
I("Books, all of them, put on the shelf.",
  put(O("book", n="all"), on(O("shelf"))),
  scene=S(o("book_1", 0.3, 0.3), o("book_2", 0.3, 0.05), R("shelf_1", 0.65, -0.15, size=(0.3, 0.4, 0.02))),
  out=[["book_1", "book_2"], "shelf_1", ["book_1", "book_2"], "shelf_1"], note="topic first, verb last; all books onto the shelf")
I("Two banana put in the bowl.",
  put(O("banana", n=2), in_(O("bowl"))),
  scene=S(o("banana_1", 0.3, 0.3), o("banana_2", 0.3, 0.05), R("bowl_1", 0.65, -0.2, size=(0.2, 0.2, 0.08))),
  out=[["banana_1", "banana_2"], "bowl_1", ["banana_1", "banana_2"], "bowl_1"],
  note="a noun left singular after a number is that plural; exactly two bananas")
I("Please put the all forks in drawer.",
  put(O("fork", n="all"), in_(O("drawer"))),
  scene=S(o("fork_1", 0.3, 0.3), o("fork_2", 0.3, 0.05), o("fork_3", 0.3, -0.2), R("drawer_1", 0.65, -0.1)),
  out=[["fork_1", "fork_2", "fork_3"], "drawer_1"] * 3, note="'the all forks' = all the forks; article drop on drawer")
sec(H, "negation", N, first=101)
I("Not red pen, black pen you take.",
  pick(O("pen", "black", ex=[O("pen", "red")])),
  scene=S(o("pen_1", 0.5, 0.25, "red"), o("pen_2", 0.5, 0.0, "black"), o("pen_3", 0.5, -0.25, "blue"), cam=False),
  out=["pen_2"], note="'not the red X, the black X': one phrase, exclude keeps its noun; verb last")
I("Give to me the bottle which not is empty.",
  pick(O("bottle"), un=["empty"]),
  scene=S(o("bottle_1", 0.5, 0.2), o("bottle_2", 0.5, -0.2), cam=False), out=["defer"],
  note="a negated condition word with no slot: the modifier is reported, defer")
sec(H, "middle", N, first=101)
I("I need the can in middle of three.",
  pick(O("can"), af=["middle"]),
  scene=S(*row("can", 3, colors=["silver", "silver", "silver"]), cam=False), out=["can_2"],
  note="'in middle of three' = the middle one, the number restates the set (no count)")
sec(H, "typo", N, first=101)
I("Put the tomatos in the bowl.",
  put(O("tomato", n="all"), in_(O("bowl"))),
  scene=S(o("tomato_1", 0.3, 0.3), o("tomato_2", 0.3, 0.1), R("bowl_1", 0.65, -0.2, size=(0.2, 0.2, 0.08))),
  out=[["tomato_1", "tomato_2"], "bowl_1", ["tomato_1", "tomato_2"], "bowl_1"],
  note="'tomatos' corrected to the bare plural tomatoes: count all")
sec(H, "correction", N, first=101)
I("Take yellow cup. Sorry, green cup I meant.",
  pick(O("cup", "green")),
  scene=S(o("cup_1", 0.5, 0.25, "yellow"), o("cup_2", 0.5, 0.0, "green"), o("cup_3", 0.5, -0.25, "green"), cam=False),
  out=["defer"], note="the correction keeps the green cup; two green cups alike: ambiguous, defer")
sec(H, "verb-unsupported", N, first=101)
I("The box, open it please.", err=True, note="open is unsupported and nothing else is asked")
sec(H, "region", N, first=101)
I("Remove the mug from on the book and put on the table center.",
  put(O("mug"), on(T("center")), on(O("book"))),
  scene=S(table(), o("book_1", 0.3, 0.3), o("mug_1", 0.3, 0.3, "white", z=0.08), o("mug_2", 0.3, -0.3, "white")),
  out=["mug_1", "table_1"], note="the source 'from on the book' = on the book; the mug there goes to the table centre region")
sec(H, "cue-scope", N, first=101)
I("The glass on left of me, give.",
  pick(O("glass"), af=["leftmost"], cue="user"),
  scene=S(*row("glass", 3)), out=["glass_3"],
  note="'on left of me' = my left: user cue, no posed user, read in the external camera whose left is -y: glass_3")
sec(H, "pronoun", N, first=101)
I("Take the lemon and after put it in bowl.",
  put(O("lemon"), in_(O("bowl"))),
  scene=S(o("lemon_1", 0.3, 0.3), o("lime_1", 0.3, 0.1), R("bowl_1", 0.6, -0.2)), out=["lemon_1", "bowl_1"],
  note="'after' = then; 'it' is the held lemon")
sec(H, "multiword", N, first=101)
I("The water bottle blue one, put in the lunch box please.",
  put(O("water bottle", "blue"), in_(O("lunch box"))),
  scene=S(o("water-bottle_1", 0.3, 0.3, "blue", size=(0.07, 0.07, 0.2)),
          o("water-bottle_2", 0.3, 0.1, "pink", size=(0.07, 0.07, 0.2)),
          R("lunch-box_1", 0.65, -0.2, size=(0.25, 0.18, 0.1))),
  out=["water-bottle_1", "lunch-box_1"], note="'blue one' after the noun restates it; multi-word names as said")

sec(H, "politeness", N, first=101)
I("Please, sir, kindly give me the small spoon, thank you.",
  pick(O("spoon", s="small")),
  scene=S(o("spoon_1", 0.5, 0.2, size=(0.12, 0.03, 0.02), size_attr="small"),
          o("spoon_2", 0.5, -0.2, size=(0.2, 0.04, 0.02), size_attr="large"), cam=False), out=["spoon_1"],
  note="vocative and politeness consumed; the small spoon")
sec(H, "frame-conflict", N, first=101)
I("The cup on left, on my left and also the left of robot.",
  pick(O("cup"), af=["leftmost"], conflict=("user", "robot")),
  scene=S(*row("cup", 3, colors=["white", "white", "white"])), out=["defer"],
  note="one side said for two viewers together, not a correction: frame conflict, defer")
sec(H, "comparative", N, first=101)
I("Take bottle more tall than the vase.",
  pick(O("bottle"), A("taller_than", O("vase"))),
  scene=S(o("vase_1", 0.5, 0.35, size=(0.1, 0.1, 0.2)), o("bottle_1", 0.5, 0.1, size=(0.07, 0.07, 0.3)),
          o("bottle_2", 0.5, -0.2, size=(0.07, 0.07, 0.12)), cam=False), out=["bottle_1"],
  note="'more tall than' = taller_than; only bottle_1 (30 cm) is taller than the 20 cm vase")

# ============================================================================= night-shift
sec(H, "correction", W, first=101)
I("grab the red bin. no, the blue one",
  pick(O("bin", "blue")),
  scene=S(o("bin_1", 0.5, 0.25, "red", size=(0.2, 0.2, 0.25)), o("bin_2", 0.5, -0.05, "blue", size=(0.2, 0.2, 0.25)),
          cam=False), out=["bin_2"], note="'no,' corrects the colour; the blue bin")
I("grab the flashlight by the door. scratch that, the one by the radio",
  pick(O("flashlight"), near(O("radio"))),
  scene=S(o("radio_1", 0.5, 0.35, size=(0.2, 0.08, 0.12)), o("flashlight_1", 0.5, 0.2, size=(0.15, 0.04, 0.04)),
          o("flashlight_2", 0.5, -0.3, size=(0.15, 0.04, 0.04)), cam=False), out=["flashlight_1"],
  note="'scratch that' retracts 'by the door'; the flashlight near the radio")
I("the big flashlight, no, the little one, put it in the drawer",
  put(O("flashlight", s="small"), in_(O("drawer"))),
  scene=S(o("flashlight_1", 0.3, 0.3, size=(0.25, 0.06, 0.06), size_attr="large"),
          o("flashlight_2", 0.3, 0.05, size=(0.12, 0.03, 0.03), size_attr="small"), R("drawer_1", 0.65, -0.2)),
  out=["flashlight_2", "drawer_1"], note="the size corrected from big to little; the small flashlight into the drawer")
I("put the tape on the shelf. nah, in the box",
  put(O("tape"), in_(O("box"))),
  scene=S(o("tape_1", 0.3, 0.3, size=(0.1, 0.1, 0.05)), R("shelf_1", 0.65, 0.2, size=(0.3, 0.3, 0.02)),
          R("box_1", 0.65, -0.2, size=(0.2, 0.2, 0.15))),
  out=["tape_1", "box_1"], note="'nah' corrects the destination: the box, not the shelf")
sec(H, "plain", W, first=101)
I("just put the scanner back in the charger",
  put(O("scanner"), in_(O("charger"))),
  scene=S(o("scanner_1", 0.3, 0.3, size=(0.06, 0.15, 0.04)), R("charger_1", 0.6, -0.2, size=(0.1, 0.2, 0.05))),
  out=["scanner_1", "charger_1"], note="'back' of return consumed; the 6 cm scanner fits the 10 cm cradle")
I("move the printer paper to the cart",
  put(O("printer paper"), on(O("cart"))),
  scene=S(o("printer-paper_1", 0.3, 0.3, size=(0.3, 0.21, 0.05)), R("cart_1", 0.65, -0.15, size=(0.45, 0.35, 0.1))),
  out=["printer-paper_1", "cart_1"], note="'to' a support = on")
I("ugh. mop bucket goes by the door. scratch that, next to the sink",
  put(O("mop bucket"), nxt(O("sink"))), cls="correction",
  scene=S(o("mop-bucket_1", 0.3, 0.3, size=(0.3, 0.25, 0.3)), R("sink_1", 0.65, -0.2, size=(0.4, 0.35, 0.15))),
  out=["mop-bucket_1", "sink_1"], note="'scratch that' retracts 'by the door'; the later destination holds")
I("stack the crate on the wooden pallet",
  put(O("crate"), on(O("pallet", m="wood"))),
  scene=S(o("crate_1", 0.3, 0.3, size=(0.3, 0.2, 0.2)), R("pallet_1", 0.65, -0.05, size=(0.5, 0.4, 0.1), material="wood"),
          R("pallet_2", 0.25, -0.35, size=(0.3, 0.25, 0.1), material="plastic")),
  out=["crate_1", "pallet_1"], note="stack on = put on; the wooden pallet")
sec(H, "pronoun", W, first=101)
I("the clipboard on the right. hand it over",
  pick(O("clipboard"), af=["rightmost"]),
  scene=S(o("clipboard_1", 0.5, 0.25, size=(0.23, 0.32, 0.02)), o("clipboard_2", 0.5, -0.2, size=(0.23, 0.32, 0.02)),
          cam=False), out=["clipboard_2"], note="'hand it over' after the phrase names the same object: one pick")
sec(H, "ordinal", W, first=101)
I("second crate from the front, the blue one i guess",
  pick(O("crate", "blue"), af=[("frontmost", 2)]),
  scene=S(*col("crate", 3, x0=0.25, dx=0.25, colors=["blue", "blue", "blue"], size=(0.2, 0.2, 0.15)), cam=False),
  out=["crate_2"], note="hedge 'i guess' consumed; the second blue crate nearest the robot")
sec(H, "plural", W, first=101)
I("put all the mugs in the dishwasher. all of them. yeah",
  put(O("mug", n="all"), in_(O("dishwasher"))),
  scene=S(o("mug_1", 0.3, 0.3), o("mug_2", 0.3, 0.1), R("dishwasher_1", 0.65, -0.2, size=(0.45, 0.4, 0.3))),
  out=[["mug_1", "mug_2"], "dishwasher_1", ["mug_1", "mug_2"], "dishwasher_1"],
  note="'all of them. yeah' restates the plural; filler yeah")
sec(H, "attribute", W, first=101)
I("the thermos. the tall one. the steel one",
  pick(O("thermos", s="large", m="metal")),
  scene=S(o("thermos_1", 0.5, 0.3, size=(0.08, 0.08, 0.3), size_attr="large", material="metal"),
          o("thermos_2", 0.5, 0.05, size=(0.07, 0.07, 0.15), size_attr="small", material="metal"),
          o("thermos_3", 0.5, -0.25, size=(0.08, 0.08, 0.3), size_attr="large", material="plastic"), cam=False),
  out=["thermos_1"], note="restated head: one phrase with the union of modifiers; tall -> large, steel -> metal")
sec(H, "relation", W, first=101)
I("drop the badge in the tray by the phone",
  put(O("badge"), in_(O("tray")), dest_extra=(near(O("phone"), 0),)),
  scene=S(o("badge_1", 0.3, 0.3, size=(0.09, 0.06, 0.01)), o("phone_1", 0.65, 0.3, size=(0.08, 0.16, 0.02)),
          R("tray_1", 0.65, 0.05), R("tray_2", 0.65, -0.35)),
  out=["badge_1", "tray_1"], note="'the tray by the phone': the near anchor relates to the destination anchor (index 0)")
I("the tape, left of the stapler, grab it",
  pick(O("tape"), left(O("stapler"))),
  scene=S(o("stapler_1", 0.5, 0.0, size=(0.15, 0.04, 0.05)), o("tape_1", 0.5, 0.15, size=(0.08, 0.08, 0.04)),
          o("tape_2", 0.5, -0.3, size=(0.08, 0.08, 0.04)), cam=False), out=["tape_1"],
  note="robot frame: tape_1 is to the stapler's left (+y)")
sec(H, "part", W, first=101)
I("last one. stapler goes in the top drawer",
  put(O("stapler"), in_(O("drawer", part="top drawer"))),
  scene=S(o("stapler_1", 0.3, 0.3, size=(0.15, 0.04, 0.05)), o("desk_1", 0.65, -0.15, size=(0.35, 0.4, 0.45)),
          R("drawer_1", 0.65, -0.15, size=(0.3, 0.35, 0.1), z=0.38, part_of="desk_1", part="top drawer"),
          R("drawer_2", 0.65, -0.15, size=(0.3, 0.35, 0.1), z=0.15, part_of="desk_1", part="bottom drawer")),
  out=["stapler_1", "drawer_1"], note="'last one.' is a filler; X goes in Y = put; the top drawer part")
sec(H, "verb-unsupported", W, first=101)
I("flip the sign on the door", err=True, note="flip is unsupported and nothing else is asked")
I("put the lamp on the shelf and switch it off",
  put(O("lamp"), on(O("shelf"))), top=["switch it off"],
  scene=S(o("lamp_1", 0.3, 0.3, size=(0.15, 0.15, 0.35)), R("shelf_1", 0.65, -0.15, size=(0.3, 0.4, 0.02))),
  out=["lamp_1", "shelf_1"], note="the trailing unsupported step is a top-level span; the put does not depend on it")
sec(H, "exclusion", W, first=101)
I("whatever. the pen thats not blue",
  pick(O("pen", ex=[X("blue")])),
  scene=S(o("pen_1", 0.5, 0.2, "blue"), o("pen_2", 0.5, -0.2, "red"), cam=False), out=["pen_2"],
  note="'whatever.' filler; exclude blue leaves pen_2")
sec(H, "other", W, first=101)
I("put the white mug in the sink. the other mug too",
  put(O("mug", "white"), in_(O("sink"))), put(O("mug", other=True), in_(DEST)),
  scene=S(o("mug_1", 0.3, 0.3, "white"), o("mug_2", 0.3, 0.05, "blue"), R("sink_1", 0.65, -0.2, size=(0.4, 0.35, 0.15))),
  out=["mug_1", "sink_1", "mug_2", "sink_1"], note="the other mug = not the one already put; 'too' = the same sink")
sec(H, "unparsed", W, first=101)
I("the mug thats still warm goes in the sink",
  put(O("mug"), in_(O("sink")), un=["still warm"]),
  scene=S(o("mug_1", 0.3, 0.3), o("mug_2", 0.3, 0.05), R("sink_1", 0.65, -0.2, size=(0.4, 0.35, 0.15))),
  out=["defer"], note="a touch word with no slot: reported on the pick, which defers")
sec(H, "ellipsis", W, first=101)
I("cups go on the tray. saucers too",
  put(O("cup", n="all"), on(O("tray"))), put(O("saucer", n="all"), on(DEST)),
  scene=S(o("cup_1", 0.3, 0.3), o("cup_2", 0.3, 0.15), o("saucer_1", 0.3, -0.05, size=(0.14, 0.14, 0.02)),
          o("saucer_2", 0.3, -0.25, size=(0.14, 0.14, 0.02)), R("tray_1", 0.7, 0.0, size=(0.35, 0.45, 0.03))),
  out=[["cup_1", "cup_2"], "tray_1", ["cup_1", "cup_2"], "tray_1",
       ["saucer_1", "saucer_2"], "tray_1", ["saucer_1", "saucer_2"], "tray_1"],
  note="bare plurals: X go on Y = put all; 'saucers too' = the same tray")
sec(H, "politeness", W, first=101)
I("please just stick the radio on the shelf. thanks",
  put(O("radio"), on(O("shelf"))),
  scene=S(o("radio_1", 0.3, 0.3, size=(0.2, 0.08, 0.12)), o("speaker_1", 0.3, -0.1), R("shelf_1", 0.65, -0.15, size=(0.3, 0.4, 0.02))),
  out=["radio_1", "shelf_1"], note="stick X on Y = put; please / just / thanks consumed")
sec(H, "coordination", W, first=101)
I("stapler and tape into the drawer",
  put(O("stapler"), in_(O("drawer"))), put(O("tape"), in_(O("drawer"))),
  scene=S(o("stapler_1", 0.3, 0.3, size=(0.15, 0.04, 0.05)), o("tape_1", 0.3, 0.05, size=(0.08, 0.08, 0.04)),
          R("drawer_1", 0.65, -0.2)), out=["stapler_1", "drawer_1", "tape_1", "drawer_1"],
  note="a terse 'X and Y into Z' with no verb is the put it names, once per conjunct")
