"""heldout8, part F (author F13, ids 101-199 of each class): ``non-native-4`` and
``hesitant-novice``.

``non-native-4``: a learner's English with L1 transfer (adjectives after the noun, "more big",
"of the left", "near of", article and plural slips, "over" / "at" for on, "take to me",
verb-final orders). ``hesitant-novice``: a first-time user unsure how to talk to a robot
(questions, hedges, restarts, remarks about the robot itself). Conventions: the docstring of
``items_heldout8_d.py``.
"""

from build import I, sec
from kit import *

from items_heldout8_d import b, table

H = "heldout8"
NN = "non-native-4"
HN = "hesitant-novice"

# ============================================================================ non-native-4
sec(H, "attribute", NN, first=101)
I("take the cup red, please",
  pick(O("cup", "red")),
  scene=S(*row("cup", 2, colors=["blue", "red"])), out=["cup_2"],
  note="an adjective after its noun is that attribute: the red cup")
I("bring for me the stapler grey",
  pick(O("stapler", "gray")),
  scene=S(b("stapler_1", 0.5, 0.2, "gray"), b("stapler_2", 0.5, -0.2, "black")), out=["stapler_1"],
  note="'bring X for me' = a pick (README); colour after the noun; grey -> gray")

sec(H, "negation", NN, first=101)
I("give me bottle big, not small one",
  pick(O("bottle", s="large", ex=[X(s="small")])),
  scene=S(o("bottle_1", 0.5, 0.2, size=(0.07, 0.07, 0.14), size_attr="small"),
          o("bottle_2", 0.5, -0.2, size=(0.09, 0.09, 0.3), size_attr="large")),
  out=["bottle_2"],
  note="size after the noun; the small one is excluded (one phrase with an exclude, README)")
I("no take the red mug, take the black",
  pick(O("mug", "black", ex=[O("mug", "red")])),
  scene=S(*row("mug", 3, colors=["red", "black", "white"])), out=["mug_2"],
  note="'no take X, take Y' = not X, Y: one phrase, the exclude keeps its noun (README); the elided noun is mug")

sec(H, "comparative", NN, first=101)
I("please take the more big of two bowls",
  pick(O("bowl"), af=["largest"]),
  scene=S(o("bowl_1", 0.5, 0.2, size=(0.16, 0.16, 0.07)), o("bowl_2", 0.5, -0.2, size=(0.11, 0.11, 0.05))),
  out=["bowl_1"],
  note="'more big' without 'than' = the size superlative (README); 'of two' restates the number")
I("the glass more tall than the bottle, take it",
  pick(O("glass"), A("taller_than", O("bottle"))),
  scene=S(o("glass_1", 0.5, 0.25, size=(0.07, 0.07, 0.12)), o("glass_2", 0.5, 0.0, size=(0.08, 0.08, 0.28)),
          o("bottle_1", 0.5, -0.25)),
  out=["glass_2"],
  note="'more tall than' = taller_than; 'take it' after the phrase names the same object (one pick); the "
       "bottle is 22 cm, glass_2 28 cm, glass_1 12 cm")

sec(H, "superlative", NN, first=101)
I("pick the cup most near to you",
  pick(O("cup"), af=["frontmost"], cue="robot"),
  scene=S(*col("cup", 3, x0=0.3, dx=0.15)), out=["cup_1"],
  note="'most near to you' = nearest you: frontmost with the robot cue, so the camera does not matter; cup_1")

sec(H, "ordinal", NN, first=101)
I("take second apple from left side",
  pick(O("apple"), af=[("leftmost", 2)]),
  scene=S(*row("apple", 4, colors=["red", "red", "green", "red"]), cam=False), out=["apple_2"],
  note="article drops change nothing; leftmost rank 2 in the robot frame (no camera): apple_2")

sec(H, "relation", NN, first=101)
I("the spoon which stay near of the plate, give to me",
  pick(O("spoon"), near(O("plate"))),
  scene=S(o("plate_1", 0.5, 0.2), o("spoon_1", 0.5, 0.07), o("spoon_2", 0.5, -0.3)), out=["spoon_1"],
  note="'near of' = near; 'give to me' = hand me (a pick); spoon_1 lies 1.5 cm from the plate's edge, spoon_2 40 cm")

sec(H, "region", NN, first=101)
I("put the book red on left side of table",
  put(O("book", "red"), on(T("left"))),
  scene=S(table(), o("book_1", 0.4, -0.1, "red"), o("book_2", 0.4, -0.35, "green"), cam=False),
  out=["book_1", "table_1"],
  note="colour after the noun; the table's left half as the destination, robot frame only (no camera)")

sec(H, "plural", NN, first=101)
I("put two cup in the sink",
  put(O("cup", n=2), in_(O("sink"))),
  scene=S(o("cup_1", 0.35, 0.2), o("cup_2", 0.35, 0.0), o("mug_1", 0.35, -0.2),
          o("sink_1", 0.7, 0.0, size=(0.4, 0.3, 0.15), z=0.075)),
  out=[["cup_1", "cup_2"], "sink_1", ["cup_1", "cup_2"], "sink_1"],
  note="'two cup' = count 2 (plural slip); the scene holds exactly two cups (the mug is another kind)")
I("take all block and put in box",
  put(O("block", n="all"), in_(O("box"))),
  scene=S(o("block_1", 0.35, 0.2, "red"), o("block_2", 0.35, 0.0, "blue"), o("block_3", 0.35, -0.2, "green"),
          o("box_1", 0.7, 0.0, size=(0.3, 0.25, 0.15))),
  out=[["block_1", "block_2", "block_3"], "box_1", ["block_1", "block_2", "block_3"], "box_1",
       ["block_1", "block_2", "block_3"], "box_1"],
  note="'all block' = count all: three pick / place pairs into the one box")

sec(H, "coordination", NN, first=101)
I("put fork and knife in drawer",
  put(O("fork"), in_(O("drawer"))), put(O("knife"), in_(O("drawer"))),
  scene=S(o("fork_1", 0.35, 0.15), o("knife_1", 0.35, -0.1), o("drawer_1", 0.7, 0.0, size=(0.28, 0.36, 0.1),
                                                                    graspable=False)),
  out=["fork_1", "drawer_1", "knife_1", "drawer_1"],
  note="article drops; a coordinated list sharing one destination: two pairs")

sec(H, "ellipsis", NN, first=101)
I("the orange put in bowl, the lemon also",
  put(O("orange"), in_(O("bowl"))), put(O("lemon"), in_(DEST)),
  scene=S(o("orange_1", 0.35, 0.2, "orange"), o("lemon_1", 0.35, -0.05, "yellow"), o("bowl_1", 0.7, 0.15),
          o("plate_1", 0.7, -0.25)),
  out=["orange_1", "bowl_1", "lemon_1", "bowl_1"],
  note="verb-final order; 'also' after the next object = too: the same destination (README)")

sec(H, "exclusion", NN, first=101)
I("all the pen except blue, put in the cup",
  put(O("pen", n="all", ex=[X("blue")]), in_(O("cup"))),
  scene=S(b("pen_1", 0.35, 0.2, "red"), b("pen_2", 0.35, 0.05, "black"), b("pen_3", 0.35, -0.1, "blue"),
          o("cup_1", 0.7, 0.0)),
  out=[["pen_1", "pen_2"], "cup_1", ["pen_1", "pen_2"], "cup_1"],
  note="count all with the blue pen excluded: the red and the black pen into the cup")

sec(H, "verb", NN, first=101)
I("you have the apple now, put it at the plate",
  place(HELD, on(O("plate"))),
  scene=S(o("apple_1", 0.4, 0.0, "red", z=0.3), o("plate_1", 0.7, 0.2), o("bowl_1", 0.7, -0.2), held="apple_1"),
  out=["plate_1"],
  note="the held apple: only a place; 'at the plate' = on a support (README)")

sec(H, "cue-scope", NN, first=101)
I("from my side, take the bottle of the right",
  pick(O("bottle"), af=["rightmost"], cue="user"),
  scene=S(*row("bottle", 3)), out=["bottle_1"],
  note="'from my side' = cue user (README); 'the X of the right' = rightmost; no user pose, so the camera's "
       "view: its right is +y, bottle_1")

sec(H, "middle", NN, first=101)
I("the plate of middle, put over it the cup",
  put(O("cup"), on(O("plate")), daf=["middle"]),
  scene=S(*row("plate", 3, x=0.65, y0=0.25, dy=-0.25), o("cup_1", 0.3, 0.0)),
  out=["cup_1", "plate_2"],
  note="'the X of middle' = middle (README); 'put over it' = on it (convention); the middle plate of three in a "
       "row is plate_2 in every frame")

sec(H, "part", NN, first=101)
I("put spoon inside of the drawer of top",
  put(O("spoon"), in_(O("drawer", part="top drawer"))),
  scene=S(o("spoon_1", 0.35, -0.1),
          o("cabinet_1", 0.7, 0.3, z=0.2, graspable=False),
          o("drawer_top", 0.7, 0.3, cat="drawer", z=0.33, part_of="cabinet_1", part="top drawer", graspable=False),
          o("drawer_bottom", 0.7, 0.3, cat="drawer", z=0.08, part_of="cabinet_1", part="bottom drawer",
            graspable=False)),
  out=["spoon_1", "drawer_top"],
  note="'inside of' = in; 'the drawer of top' = the top drawer (a part, no parent named)")

sec(H, "other", NN, first=101)
I("put red block in box, then other block put on plate",
  put(O("block", "red"), in_(O("box"))), put(O("block", other=True), on(O("plate"))),
  scene=S(o("block_1", 0.35, 0.15, "red"), o("block_2", 0.35, -0.1, "blue"), o("box_1", 0.7, 0.2, size=(0.2, 0.2, 0.12)),
          o("plate_1", 0.7, -0.2)),
  out=["block_1", "box_1", "block_2", "plate_1"],
  note="'other block' = not the block the first put moved: block_2; verb-final second clause")

sec(H, "typo", NN, first=101)
I("take the bottel of water",
  pick(O("water bottle")),
  scene=S(o("water-bottle_1", 0.5, 0.2, cat="water bottle"), o("wine-bottle_1", 0.5, -0.2, cat="wine bottle")),
  out=["water-bottle_1"],
  note="typo corrected; 'a bottle of X' = 'X bottle' (README); the wine bottle is another kind")

sec(H, "politeness", NN, first=101)
I("please, you can give me the pear green? thank you",
  pick(O("pear", "green")),
  scene=S(o("pear_1", 0.5, 0.2, "yellow"), o("pear_2", 0.5, -0.2, "green")), out=["pear_2"],
  note="'you can' is a learner's request frame, 'thank you' politeness; colour after the noun")

sec(H, "plain", NN, first=101)
I("take the white cup from table",
  pick(O("cup", "white"), on(O("table"))),
  scene=S(table(), o("cup_1", 0.5, 0.2, "white"), o("cup_2", 0.5, -0.2, "blue")), out=["cup_1"],
  note="'from table' = the source on the table (README: from a support); one white cup")
I("put the tomato in basket",
  put(O("tomato"), in_(O("basket"))),
  scene=S(o("tomato_1", 0.35, 0.15, "red"), o("apple_1", 0.35, -0.1, "red"), o("basket_1", 0.7, 0.0)),
  out=["tomato_1", "basket_1"],
  note="article drop; one tomato, one basket")
I("grab the black marker and put on the book",
  put(O("marker", "black"), on(O("book"))),
  scene=S(o("marker_1", 0.35, 0.15, "black"), o("marker_2", 0.35, -0.05, "red"), o("book_1", 0.7, 0.0)),
  out=["marker_1", "book_1"],
  note="the object of the put is elided after 'and put' (the held marker); one book")

I("please put banana over the plate",
  put(O("banana"), on(O("plate"))),
  scene=S(o("banana_1", 0.35, 0.0, "yellow"), o("plate_1", 0.7, 0.2), o("bowl_1", 0.7, -0.2)),
  out=["banana_1", "plate_1"],
  note="'over the plate' as a destination = on it (convention); one plate")
I("I want the spoon of wood",
  pick(O("spoon", m="wood")),
  scene=S(o("spoon_1", 0.5, 0.2, material="metal"), o("spoon_2", 0.5, -0.2, material="wood")), out=["spoon_2"],
  note="'X of <material>' = that material (README); 'I want' = pick")

sec(H, "correction", NN, first=101)
I("take the bowl green... no, the bowl yellow",
  pick(O("bowl", "yellow")),
  scene=S(*row("bowl", 2, colors=["green", "yellow"])), out=["bowl_2"],
  note="'no,' after the phrase marks a self-correction: the yellow bowl")

sec(H, "unparsed", NN, first=101)
I("take to me the cup with flowers drawing",
  pick(O("cup"), un=("flowers drawing",)),
  scene=S(*row("cup", 2, colors=["white", "white"])), out=["defer"],
  note="'take to me' = hand me; a printed pattern is a with-phrase the program cannot carry: reported, defer")
I("take to me the scissor with black handle",
  pick(O("scissors"), un=("black handle",)),
  scene=S(o("scissors_1", 0.5, 0.2), o("scissors_2", 0.5, -0.2)), out=["defer"],
  note="'scissor' = scissors (README); a colour of a part is reported with its noun (README): defer")

# ============================================================================ hesitant-novice
sec(H, "politeness", HN, first=101)
I("um, hi. could you maybe pick up the blue cup? is that how this works?",
  pick(O("cup", "blue")),
  scene=S(*row("cup", 2, colors=["blue", "red"])), out=["cup_1"],
  note="fillers, a hedge, a request frame and a remark about the robot (convention) are consumed")

sec(H, "correction", HN, first=101)
I("grab the- sorry, pick up the red apple",
  pick(O("apple", "red")),
  scene=S(*row("apple", 2, colors=["green", "red"])), out=["apple_2"],
  note="a phrase cut off by a dash and restarted: only the completed request holds")
I("put the, the banana, no wait, the pear in the bowl",
  put(O("pear"), in_(O("bowl"))),
  scene=S(o("banana_1", 0.35, 0.2, "yellow"), o("pear_1", 0.35, -0.05, "green"), o("bowl_1", 0.7, 0.0)),
  out=["pear_1", "bowl_1"],
  note="'no wait' retracts the banana; the pear goes in the one bowl")

sec(H, "frame-conflict", HN, first=101)
I("the mug on the left... my left or your left, im not sure how you see it",
  pick(O("mug"), af=["leftmost"], conflict=("user", "robot")),
  scene=S(*row("mug", 2), user=True), out=["defer"],
  note="the speaker names both viewers for one side: frame conflict user / robot; with the user across the "
       "table the two lefts are different mugs, so the view must be asked; the remark about the robot is a filler")

sec(H, "pronoun", HN, first=101)
I("okay so you're holding the sponge now right? can you put it in the sink",
  place(HELD, in_(O("sink"))),
  scene=S(o("sponge_1", 0.4, 0.0, "yellow", z=0.3), o("sink_1", 0.7, -0.1, size=(0.4, 0.3, 0.15), z=0.075),
          o("sponge_2", 0.35, 0.3, "green"), held="sponge_1"),
  out=["sink_1"],
  note="the held sponge (README heldout7: 'you've got the X now, put it on Y' = only a place); one sink")

sec(H, "verb", HN, first=101)
I("do i say pick or grab? anyway, grab the stapler please",
  pick(O("stapler")),
  scene=S(b("stapler_1", 0.5, 0.2, "black"), b("tape-dispenser_1", 0.5, -0.2, "black", cat="tape dispenser")),
  out=["stapler_1"],
  note="a question about how to talk to the robot names no object: a filler (convention); one stapler")

sec(H, "comparative", HN, first=101)
I("can you see the two bowls? i want the smaller one",
  pick(O("bowl"), af=["smallest"]),
  scene=S(o("bowl_1", 0.5, 0.2, size=(0.16, 0.16, 0.07)), o("bowl_2", 0.5, -0.2, size=(0.1, 0.1, 0.05))),
  out=["bowl_2"],
  note="a scene remark adds no count (README); 'the smaller one' without 'than' = smallest; 'i want' = pick")

sec(H, "ordinal", HN, first=101)
I("i think it's the second mug from the right? maybe? that one",
  pick(O("mug"), af=[("rightmost", 2)]),
  scene=S(*row("mug", 4), cam=False), out=["mug_3"],
  note="hedges consumed; 'that one' points at the same phrase; rightmost rank 2 in the robot frame: mug_3")

sec(H, "ellipsis", HN, first=101)
I("put the fork in the cup... and the spoon too i guess?",
  put(O("fork"), in_(O("cup"))), put(O("spoon"), in_(DEST)),
  scene=S(o("fork_1", 0.35, 0.2), o("spoon_1", 0.35, 0.0), o("cup_1", 0.7, 0.15), o("mug_1", 0.7, -0.2)),
  out=["fork_1", "cup_1", "spoon_1", "cup_1"],
  note="'the spoon too' = the same destination (README); the hedge is a filler")

sec(H, "coordination", HN, first=101)
I("could you move the apple to the plate and, um, the orange to the bowl?",
  put(O("apple"), on(O("plate"))), put(O("orange"), in_(O("bowl"))),
  scene=S(o("apple_1", 0.35, 0.2, "red"), o("orange_1", 0.35, -0.05, "orange"), o("plate_1", 0.7, 0.25),
          o("bowl_1", 0.7, -0.2)),
  out=["apple_1", "plate_1", "orange_1", "bowl_1"],
  note="'move X to Y' = put, 'to' read by the landmark's kind: on the plate, in the bowl (README)")

sec(H, "plural", HN, first=101)
I("can you put both of the yellow blocks in the box? if that's possible",
  put(O("block", "yellow", n=2), in_(O("box"))),
  scene=S(o("block_1", 0.35, 0.2, "yellow"), o("block_2", 0.35, 0.0, "yellow"), o("block_3", 0.35, -0.2, "red"),
          o("box_1", 0.7, 0.0, size=(0.25, 0.2, 0.12))),
  out=[["block_1", "block_2"], "box_1", ["block_1", "block_2"], "box_1"],
  note="'both of the X' = count 2; exactly two yellow blocks; 'if that's possible' is politeness")

sec(H, "unparsed", HN, first=101)
I("um, the cup, the one my sister used earlier",
  pick(O("cup"), un=("sister used earlier",)),
  scene=S(*row("cup", 2, colors=["white", "white"])), out=["defer"],
  note="who used it is a relative clause the program cannot carry (README: habits and owners): reported, defer")

sec(H, "negation", HN, first=101)
I("sorry, not the red bottle, i meant the green one",
  pick(O("bottle", "green", ex=[O("bottle", "red")])),
  scene=S(*row("bottle", 2, colors=["red", "green"])), out=["bottle_2"],
  note="a correction marked by 'not' stays an exclusion (README); the green bottle")

sec(H, "cue-scope", HN, first=101)
I("from where i'm standing, the mug on the right. does that make sense?",
  pick(O("mug"), af=["rightmost"], cue="user"),
  scene=S(*row("mug", 3)), out=["mug_1"],
  note="'from where I'm standing' = cue user (README); no user pose: the camera's view, its right is +y; the "
       "closing question is a filler")

sec(H, "typo", HN, first=101)
I("pick up the black remot please, sorry im bad at typing",
  pick(O("remote", "black")),
  scene=S(o("remote_1", 0.5, 0.2, "black", size=(0.17, 0.05, 0.02)), o("remote_2", 0.5, -0.2, "gray",
                                                                       size=(0.17, 0.05, 0.02))),
  out=["remote_1"],
  note="typo corrected ('remote'); the apology about typing names no object: a filler")

sec(H, "verb-unsupported", HN, first=101)
I("can you open the jar? or is that not something you do", err=True,
  note="opening is unsupported and is the whole request: an error (the rest is a remark)")
I("put the cup in the sink and then, um, could you wash it?",
  put(O("cup"), in_(O("sink"))), top=("wash it",),
  scene=S(o("cup_1", 0.35, 0.1, "white"), o("sink_1", 0.7, -0.1, size=(0.4, 0.3, 0.15), z=0.075)),
  out=["cup_1", "sink_1"],
  note="a trailing unsupported step is a top-level span; the put does not depend on it and executes (README)")

sec(H, "plain", HN, first=101)
I("hello robot, i need the scissors",
  pick(O("scissors")),
  scene=S(o("scissors_1", 0.5, 0.2), o("knife_1", 0.5, -0.2)), out=["scissors_1"],
  note="'hello robot' is a greeting / vocative, 'i need' a request frame; one pair of scissors")
I("um... the green bowl? can you get that for me",
  pick(O("bowl", "green")),
  scene=S(*row("bowl", 2, colors=["white", "green"])), out=["bowl_2"],
  note="the phrase said first, then 'get that for me' names it (one pick); 'for me' after a pick is handing over")

I("sorry, first time doing this. can you pick up the orange?",
  pick(O("orange")),
  scene=S(o("orange_1", 0.5, 0.2, "orange"), o("lemon_1", 0.5, -0.2, "yellow")), out=["orange_1"],
  note="the remark about the talk is a filler (convention); one orange")
I("hi! um. i'd like the white mug please",
  pick(O("mug", "white")),
  scene=S(*row("mug", 2, colors=["white", "black"])), out=["mug_1"],
  note="greeting, filler and request frame ('I'd like' = pick, README) consumed")

sec(H, "relation", HN, first=101)
I("the cup next to the laptop, is that clear enough?",
  pick(O("cup"), nxt(O("laptop"))),
  scene=S(b("laptop_1", 0.5, 0.0), o("cup_1", 0.5, 0.16), o("cup_2", 0.5, -0.4)), out=["cup_1"],
  note="cup_1 stands 0.5 cm from the laptop's edge, cup_2 24 cm; the closing question is a filler")

sec(H, "superlative", HN, first=101)
I("i guess the one closest to you? the bottle i mean",
  pick(O("bottle"), af=["frontmost"], cue="robot"),
  scene=S(*col("bottle", 3, x0=0.3, dx=0.15)), out=["bottle_1"],
  note="a word search settling on the name ('the one ... the bottle i mean'); closest to you = frontmost + robot cue")

sec(H, "other", HN, first=101)
I("first put the red mug on the tray. then, hmm, the other mug on the tray too?",
  put(O("mug", "red"), on(O("tray"))), put(O("mug", other=True), on(O("tray"))),
  scene=S(o("mug_1", 0.35, 0.15, "red"), o("mug_2", 0.35, -0.1, "white"), o("tray_1", 0.7, 0.0, size=(0.4, 0.3, 0.03))),
  out=["mug_1", "tray_1", "mug_2", "tray_1"],
  note="'the other mug' = not the one the first put moved; the destination is restated, so it is the tray "
       "phrase again (README), 'too' consumed")

# ---------------------------------------------------------------------------- deferrals
sec(H, "superlative", NN, first=101)
I("take the cup of the left",
  pick(O("cup"), af=["leftmost"]),
  scene=S(*row("cup", 3, colors=["white", "white", "white"])), out=["defer"],
  note="'the X of the left' = leftmost (README); no cue and the camera is there: the frames disagree, defer")
sec(H, "plural", NN, first=101)
I("put three apple in basket",
  put(O("apple", n=3), in_(O("basket"))),
  scene=S(o("apple_1", 0.35, 0.15, "red"), o("apple_2", 0.35, -0.1, "red"), o("basket_1", 0.7, 0.0)),
  out=["defer"],
  note="'three apple' = count 3 but the scene holds two apples: clarify")
sec(H, "negation", NN, first=101)
I("take the pen, not the black",
  pick(O("pen", ex=[X("black")])),
  scene=S(b("pen_1", 0.5, 0.25, "black"), b("pen_2", 0.5, 0.0, "red"), b("pen_3", 0.5, -0.25, "blue")),
  out=["defer"],
  note="the black pen is excluded but a red and a blue pen are left: ask")
sec(H, "plain", HN, first=101)
I("can you grab the cup? there's a few of them i think",
  pick(O("cup")),
  scene=S(*row("cup", 3, colors=["white", "white", "white"])), out=["defer"],
  note="a scene remark adds no count (README); three identical cups: ask")
sec(H, "superlative", HN, first=101)
I("the mug, uh, the left one i guess",
  pick(O("mug"), af=["leftmost"]),
  scene=S(*row("mug", 2)), out=["defer"],
  note="a restated head with 'left one' = leftmost mug; the camera is there and no cue: the frames disagree")
sec(H, "attribute", HN, first=101)
I("could you pick up the blue mug? i hope i'm saying it right",
  pick(O("mug", "blue")),
  scene=S(*row("mug", 2, colors=["red", "white"])), out=["defer"],
  note="no mug is blue: missing-target; the remark about the talk is a filler")
sec(H, "other", HN, first=101)
I("is it ok if you take the other spoon?",
  pick(O("spoon", other=True)),
  scene=S(*row("spoon", 2)), out=["defer"],
  note="'the other X' with no earlier primitive still sets other (README): nothing to contrast with, defer")
sec(H, "pronoun", HN, first=101)
I("um, can you just pick it up?",
  pick(O("object")),
  scene=S(o("mug_1", 0.5, 0.2, "white"), o("apple_1", 0.5, -0.2, "red")), out=["defer"],
  note="'it' with nothing held and no noun = category object (README); two objects fit: ask")
sec(H, "politeness", HN, first=101)
I("if it's not too much trouble, could you put the lime in the glass bowl, thanks!",
  put(O("lime"), in_(O("bowl", m="glass"))),
  scene=S(o("lime_1", 0.35, 0.1, "green"), o("bowl_1", 0.7, 0.2, material="glass"), o("bowl_2", 0.7, -0.2, material="plastic")),
  out=["lime_1", "bowl_1"],
  note="politeness frames consumed; the glass bowl is bowl_1")
