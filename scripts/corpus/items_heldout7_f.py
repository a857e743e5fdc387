"""Heldout7 split, part F (author F11, ids 101-199 of each class): ``non-native-3`` (a
learner's English with L1 transfer: adjective after the noun, object-first word order,
article drops, plural slips, "more big", "near of", "can you to", "I need that you") and
``rambling`` (long spoken instructions with asides, restarts and hedges). Conventions: see
``items_heldout7_d.py``'s docstring.
"""

from build import I, sec
from kit import *

H = "heldout7"
TB = o("table_1", 0.5, 0.0, size=(1.0, 1.2, 0.02), z=-0.01)
N = "non-native-3"
R = "rambling"

# ================================================================== non-native-3
sec(H, "attribute", N, first=101)
I("take cup red, please", pick(O("cup", "red")),
  scene=S(o("cup_1", 0.5, 0.2, "white"), o("cup_2", 0.5, -0.2, "red")), out=["cup_2"],
  note="colour after the noun (L1 order) is still the colour; one red cup")
I("give me the plate of plastic, not of glass", pick(O("plate", m="plastic", ex=[X(m="glass")])),
  scene=S(o("plate_1", 0.5, 0.25, material="glass"), o("plate_2", 0.5, -0.2, material="plastic")), out=["plate_2"],
  note="'X of plastic' = plastic X; the glass plate is excluded; plate_2")
sec(H, "plural", N, first=101)
I("put two apple to basket", put(O("apple", n=2), in_(O("basket"))),
  scene=S(o("apple_1", 0.4, 0.2), o("apple_2", 0.4, 0.0), o("lemon_1", 0.4, -0.2), o("basket_1", 0.72, 0.0, receptacle=True)),
  out=[["apple_1", "apple_2"], "basket_1", ["apple_1", "apple_2"], "basket_1"],
  note="plural slip 'two apple' = count 2; 'to' a basket = in; exactly two apples")
I("please take all block and put in the tray", put(O("block", n="all"), on(O("tray"))),
  scene=S(o("block_1", 0.4, 0.2, "red"), o("block_2", 0.4, 0.0, "blue"), o("ball_1", 0.4, -0.2), o("tray_1", 0.72, 0.0)),
  out=[["block_1", "block_2"], "tray_1", ["block_1", "block_2"], "tray_1"],
  note="'all block' = all the blocks; 'in the tray' read as on a support (README: by the landmark's kind)")
I("put the both apples into basket", put(O("apple", n=2), in_(O("basket"))),
  scene=S(o("apple_1", 0.4, 0.25, "red"), o("apple_2", 0.4, 0.0, "green"), o("apple_3", 0.4, -0.25, "red"),
          o("basket_1", 0.72, 0.0, receptacle=True)),
  out=["defer"], note="'the both X' = count 2, but there are three apples: the count does not hold, clarify")
sec(H, "superlative", N, first=101)
I("take the more big bowl", pick(O("bowl"), af=["largest"]),
  scene=S(o("bowl_1", 0.5, 0.2, size=(0.2, 0.2, 0.08)), o("bowl_2", 0.5, -0.2)), out=["bowl_1"],
  note="'more big' without 'than' = the bigger one = largest")
I("please you can take the smaller knife", pick(O("knife"), af=["smallest"]),
  scene=S(o("knife_1", 0.5, 0.2), o("knife_2", 0.5, -0.2, size=(0.12, 0.02, 0.015))), out=["knife_2"],
  note="'you can' request frame; 'the smaller knife' of two = smallest")
I("take the most big of the boxs", pick(O("box"), af=["largest"]),
  scene=S(o("box_1", 0.5, 0.25), o("box_2", 0.5, 0.0, size=(0.2, 0.15, 0.2)), o("box_3", 0.5, -0.25, size=(0.1, 0.06, 0.1))),
  out=["box_2"], note="'most big' = largest; 'boxs' = boxes (the candidates)")
sec(H, "relation", N, first=101)
I("the spoon which is near of the plate, give me", pick(O("spoon"), near(O("plate"))),
  scene=S(o("plate_1", 0.5, 0.3), o("spoon_1", 0.5, 0.1), o("spoon_2", 0.6, -0.4)), out=["spoon_1"],
  note="object-first order; 'near of' = near; spoon_1 lies by the plate")
I("give me the glass what is behind of the bottle", pick(O("glass"), behind(O("bottle"))),
  scene=S(o("bottle_1", 0.45, 0.0), o("glass_1", 0.7, 0.0), o("glass_2", 0.45, 0.3), cam=False), out=["glass_1"],
  note="'what is' = that is; 'behind of' = behind; robot frame only: glass_1 is farther from the robot than the bottle")
I("put the knife on left of the plate", put(O("knife"), left(O("plate"))),
  scene=S(o("knife_1", 0.4, -0.3), o("fork_1", 0.4, -0.1), o("plate_1", 0.7, 0.0), cam=False), out=["knife_1", "plate_1"],
  note="'on left of' = to the left of; robot frame only")
I("I need that you put the fork near to the plate", put(O("fork"), near(O("plate"))),
  scene=S(o("fork_1", 0.4, 0.25), o("spoon_1", 0.4, -0.05), o("plate_1", 0.7, -0.2)), out=["fork_1", "plate_1"],
  note="'I need that you' is a request frame; 'near to' = near")
sec(H, "multiword", N, first=101)
I("put inside of box the knife", put(O("knife"), in_(O("box"))),
  scene=S(o("knife_1", 0.4, 0.2), o("fork_1", 0.4, -0.1), o("box_1", 0.72, 0.0, receptacle=True)), out=["knife_1", "box_1"],
  note="destination before the object (L1 order); 'inside of' = in")
I("bring me the water bottle blue", pick(O("water bottle", "blue")),
  scene=S(o("water-bottle_1", 0.5, 0.2, "blue", size=(0.07, 0.07, 0.24)), o("water-bottle_2", 0.5, -0.2, "gray",
                                                                              size=(0.07, 0.07, 0.24))),
  out=["water-bottle_1"], note="the colour after the multi-word name is its colour")
sec(H, "ordinal", N, first=101)
I("the second from left bottle, pick it", pick(O("bottle"), af=[("leftmost", 2)]),
  scene=S(*row("bottle", 3), cam=False), out=["bottle_2"],
  note="'pick it' names the same bottle (one pick); robot frame only: bottle_2")
I("take third glass from right side", pick(O("glass"), af=[("rightmost", 3)]),
  scene=S(*row("glass", 4), cam=False), out=["glass_2"],
  note="'from right side' = from the right; robot frame: glass_4, glass_3, glass_2")
sec(H, "exclusion", N, first=101)
I("not red mug, I want blue mug", pick(O("mug", "blue", ex=[O("mug", "red")])),
  scene=S(o("mug_1", 0.5, 0.25, "red"), o("mug_2", 0.5, 0.0, "blue"), o("mug_3", 0.5, -0.25, "white")), out=["mug_2"],
  note="a correction marked by 'not' stays an exclusion; 'I want' = pick; one blue mug")
sec(H, "negation", N, first=101)
I("take the apple which is not inside the basket", pick(O("apple"), in_(O("basket"), neg=True)),
  scene=S(o("basket_1", 0.6, 0.2, receptacle=True), o("apple_1", 0.6, 0.2, z=0.05), o("apple_2", 0.45, -0.2)),
  out=["apple_2"], note="apple_1 lies in the basket; apple_2 is not in it")
sec(H, "correction", N, first=101)
I("put the lemon in bowl, sorry, in the cup", put(O("lemon"), in_(O("cup"))),
  scene=S(o("lemon_1", 0.4, 0.1), o("bowl_1", 0.72, 0.25, receptacle=True), o("cup_1", 0.72, -0.2, receptacle=True)),
  out=["lemon_1", "cup_1"], note="the destination after 'sorry' replaces the bowl")
sec(H, "region", N, first=101)
I("move the yellow cube to middle of table", put(O("cube", "yellow"), on(T("center"))),
  scene=S(TB, o("cube_1", 0.3, 0.35, "yellow"), o("cube_2", 0.3, -0.35, "green")), out=["cube_1", "table_1"],
  note="'the middle of the table' is the centre region (frame-free); one yellow cube")
sec(H, "verb", N, first=101)
I("put the pen at the cup", put(O("pen"), in_(O("cup"))),
  scene=S(o("pen_1", 0.4, 0.2, size=(0.14, 0.015, 0.015)), o("pencil_1", 0.4, -0.1, size=(0.17, 0.01, 0.01)),
          o("cup_1", 0.72, 0.0, receptacle=True)), out=["pen_1", "cup_1"],
  note="'at the cup' = in a container (README: read by the landmark's kind)")
sec(H, "pronoun", N, first=101)
I("take the red block and put it on blue plate", pick(O("block", "red")), place(HELD, on(O("plate", "blue"))),
  scene=S(o("block_1", 0.4, 0.2, "red"), o("block_2", 0.4, -0.1, "blue"), o("plate_1", 0.72, 0.25, "blue"),
          o("plate_2", 0.72, -0.25, "red")), out=["block_1", "plate_1"], note="it = the held red block")
sec(H, "verb-unsupported", N, first=101)
I("please open the box for me", err=True, note="open is unsupported")
sec(H, "unparsed", N, first=101)
I("give me the cup which I drank from before", pick(O("cup"), un=["drank from before"]),
  scene=S(o("cup_1", 0.5, 0.2), o("cup_2", 0.5, -0.2)), out=["defer"],
  note="what the speaker did earlier is reported (README); the pick defers")
sec(H, "politeness", N, first=101)
I("please, can you to give me the sponge, thank you", pick(O("sponge")),
  scene=S(o("sponge_1", 0.5, 0.1), o("towel_1", 0.5, -0.2, size=(0.3, 0.2, 0.01))), out=["sponge_1"],
  note="'can you to' (L1 transfer) is the request frame; politeness consumed")
sec(H, "typo", N, first=101)
I("take the scissor", pick(O("scissors")),
  scene=S(o("scissors_1", 0.5, 0.1), o("knife_1", 0.5, -0.2)), out=["scissors_1"],
  note="the singular slip 'scissor' is corrected like a typo; one pair of scissors")
sec(H, "cue-scope", N, first=101)
I("from my side, the left cup put on the right plate",
  pick(O("cup"), af=["leftmost"], cue="user"), place(HELD, on(O("plate")), af=["rightmost"], cue="user"),
  scene=S(o("cup_1", 0.4, 0.25), o("cup_2", 0.4, -0.25), o("plate_1", 0.72, 0.3), o("plate_2", 0.72, -0.3), user=True),
  out=["cup_2", "plate_1"], note="the user cue covers both; user across: left = -y, right = +y")
sec(H, "ellipsis", N, first=101)
I("put the banana on plate and also the apple", put(O("banana"), on(O("plate"))), put(O("apple"), on(DEST)),
  scene=S(o("banana_1", 0.4, 0.2), o("apple_1", 0.4, -0.1), o("plate_1", 0.72, 0.0, size=(0.26, 0.26, 0.02))),
  out=["banana_1", "plate_1", "apple_1", "plate_1"], note="'also the apple' after a put = the apple too, on the same plate")
sec(H, "plain", N, first=101)
I("give me remote control", pick(O("remote control")),
  scene=S(o("remote-control_1", 0.5, 0.1, size=(0.18, 0.05, 0.02)), o("phone_1", 0.5, -0.2, size=(0.15, 0.07, 0.01))),
  out=["remote-control_1"], note="article drop; the name as said")
I("put lemon in the cup", put(O("lemon"), in_(O("cup"))),
  scene=S(o("lemon_1", 0.4, 0.1), o("lime_1", 0.4, -0.2), o("cup_1", 0.72, 0.0, receptacle=True)),
  out=["lemon_1", "cup_1"], note="article drop")

# ================================================================== rambling
sec(H, "correction", R, first=101)
I("okay so um, could you, actually, can you grab the blue mug, the one on the right I think",
  pick(O("mug", "blue"), af=["rightmost"]),
  scene=S(o("mug_1", 0.5, 0.25, "blue"), o("mug_2", 0.5, 0.0, "red"), o("mug_3", 0.5, -0.25, "blue"), cam=False),
  out=["mug_3"],
  note="the broken-off 'could you' is restarted; 'the one on the right' restates the head; robot frame only: mug_3")
I("put the orange, no wait, sorry, I meant the lemon, put the lemon in the basket", put(O("lemon"), in_(O("basket"))),
  scene=S(o("orange_1", 0.4, 0.2, "orange"), o("lemon_1", 0.4, -0.1), o("basket_1", 0.72, 0.0, receptacle=True)),
  out=["lemon_1", "basket_1"], note="the orange is retracted; the restated request puts the lemon")
I("the bowl on my left, well, your left actually, I always mix that up",
  pick(O("bowl"), af=["leftmost"], cue="robot"),
  scene=S(o("bowl_1", 0.5, 0.25), o("bowl_2", 0.5, -0.25), user=True), out=["bowl_1"],
  note="'your left actually' corrects the frame to the robot's; the aside is a filler; robot left = +y: bowl_1")
sec(H, "attribute", R, first=101)
I("so what I'd like, and this is kind of a weird one, is for the lemon to end up in the bowl, the small bowl not the big one",
  put(O("lemon"), in_(O("bowl", s="small", ex=[X(s="large")]))),
  scene=S(o("lemon_1", 0.4, 0.0), o("bowl_1", 0.72, 0.25, size_attr="small", receptacle=True),
          o("bowl_2", 0.72, -0.25, size_attr="large", size=(0.22, 0.22, 0.08), receptacle=True)),
  out=["lemon_1", "bowl_1"],
  note="'what I'd like is for X to end up in Y' = put; the aside is a filler; the small bowl, not the large one")
sec(H, "ellipsis", R, first=101)
I("alright, um, there's a bunch of cups here, and I want, I want the second one from the left, yeah, that one",
  pick(O("cup"), af=[("leftmost", 2)]),
  scene=S(*row("cup", 4), cam=False), out=["cup_2"],
  note="'the second one' takes its noun from 'cups'; the repeated 'I want' is a restart; robot frame only")
I("so, um, the banana goes in the basket, and then, uh, oh yeah the apple goes in there too",
  put(O("banana"), in_(O("basket"))), put(O("apple"), in_(DEST)),
  scene=S(o("banana_1", 0.4, 0.2), o("apple_1", 0.4, -0.1), o("basket_1", 0.72, 0.0, receptacle=True)),
  out=["banana_1", "basket_1", "apple_1", "basket_1"], note="'in there too' = in the same basket")
sec(H, "relation", R, first=101)
I("it's been a long day honestly, um, just drop the keyring on the small tray, the one by the lamp",
  put(O("keyring"), on(O("tray", s="small")), dest_extra=(near(O("lamp"), 0),)),
  scene=S(o("keyring_1", 0.4, 0.1, size=(0.05, 0.05, 0.01)), o("lamp_1", 0.75, 0.4, size=(0.15, 0.15, 0.4)),
          o("tray_1", 0.75, 0.2, size=(0.2, 0.15, 0.02), size_attr="small"),
          o("tray_2", 0.75, -0.35, size=(0.2, 0.15, 0.02), size_attr="small"),
          o("tray_3", 0.45, -0.3, size=(0.4, 0.3, 0.02), size_attr="large")),
  out=["keyring_1", "tray_1"],
  note="two small trays: the one by the lamp is tray_1; the long-day aside is a filler")
I("hmm where was I, right, the, uh, the green bottle, could you take that and put it, put it next to the sink, I guess",
  pick(O("bottle", "green")), place(HELD, nxt(O("sink"))),
  scene=S(o("bottle_1", 0.4, 0.2, "green"), o("bottle_2", 0.4, -0.1, "brown"),
          o("sink_1", 0.72, -0.25, size=(0.4, 0.35, 0.15))),
  out=["bottle_1", "sink_1"], note="the aside and the repeated 'put it' are fillers; next to the sink")
sec(H, "plural", R, first=101)
I("so basically what I need, if you don't mind, is both of the forks in the cup, okay, thanks",
  put(O("fork", n=2), in_(O("cup"))),
  scene=S(o("fork_1", 0.4, 0.2), o("fork_2", 0.4, 0.0), o("spoon_1", 0.4, -0.2), o("cup_1", 0.72, 0.0, receptacle=True)),
  out=[["fork_1", "fork_2"], "cup_1", ["fork_1", "fork_2"], "cup_1"],
  note="'what I need is X in Y' = put X in Y; both = count 2")
sec(H, "multiword", R, first=101)
I("could you, um, could you pass me the, what's it called, the stapler thing, yeah, the stapler",
  pick(O("stapler")),
  scene=S(o("stapler_1", 0.5, 0.1, size=(0.15, 0.04, 0.05)), o("tape-dispenser_1", 0.5, -0.2)), out=["stapler_1"],
  note="the word search and 'stapler thing' settle on 'the stapler'")
sec(H, "verb-unsupported", R, first=101)
I("okay so first, um, could you wipe down the, the counter, it's all sticky", err=True,
  note="wiping is unsupported and nothing else is asked")
sec(H, "unparsed", R, first=101)
I("grab the bowl, the one I used for breakfast this morning, it should be by the sink",
  pick(O("bowl"), near(O("sink")), un=["used for breakfast this morning"]),
  scene=S(o("sink_1", 0.72, 0.3, size=(0.4, 0.35, 0.15)), o("bowl_1", 0.5, 0.3), o("bowl_2", 0.45, -0.3)),
  out=["defer"], note="what the speaker did earlier is reported: unparsed words, clarify")
sec(H, "ordinal", R, first=101)
I("there are like four glasses, and I want the third one counting from my left",
  pick(O("glass"), af=[("leftmost", 3)], cue="user"),
  scene=S(*row("glass", 4), user=True), out=["glass_2"],
  note="'four glasses' restates the candidates; user across: from the user's left glass_4, glass_3, glass_2")
sec(H, "plain", R, first=101)
I("um, hi, yeah, so if you could just pick up the scissors for me that would be great", pick(O("scissors")),
  scene=S(o("scissors_1", 0.5, 0.1), o("ruler_1", 0.5, -0.2, size=(0.3, 0.03, 0.005))), out=["scissors_1"],
  note="'if you could ... that would be great' is an indirect request: pick")
I("and, uh, the towel, that just goes in the basket, nothing fancy", put(O("towel"), in_(O("basket"))),
  scene=S(o("towel_1", 0.4, 0.1, size=(0.2, 0.15, 0.02)), o("sponge_1", 0.4, -0.2),
          o("basket_1", 0.72, 0.0, receptacle=True)),
  out=["towel_1", "basket_1"], note="'X goes in Y' = put; 'nothing fancy' is an aside, a filler")
sec(H, "negation", R, first=101)
I("the cup that's, uh, not on the saucer, that one, yeah, hand it over", pick(O("cup"), on(O("saucer"), neg=True)),
  scene=S(o("saucer_1", 0.5, 0.2, size=(0.14, 0.14, 0.015)), o("cup_1", 0.5, 0.2, z=0.065), o("cup_2", 0.5, -0.2)),
  out=["cup_2"], note="'hand it over' is the handing of the same cup; cup_1 stands on the saucer")
sec(H, "region", R, first=101)
I("and then, um, the jar, the one sitting on the left side of the table, I'd like that one moved to the right side",
  pick(O("jar"), on(T("left"))), place(HELD, on(T("right"))),
  scene=S(TB, o("jar_1", 0.5, 0.35), o("jar_2", 0.5, -0.1), cam=False), out=["jar_1", "table_1"],
  note="'I'd like that one moved to Y' = put; 'the right side' elides 'of the table'; robot frame only")
sec(H, "superlative", R, first=101)
I("okay, the candles, um, could you grab the tallest one, the one at the back maybe",
  pick(O("candle"), af=["tallest", "backmost"]),
  scene=S(o("candle_1", 0.35, 0.1, size=(0.05, 0.05, 0.1)), o("candle_2", 0.7, 0.0, size=(0.05, 0.05, 0.2)),
          o("candle_3", 0.5, -0.2, size=(0.05, 0.05, 0.12)), cam=False),
  out=["candle_2"], note="'the one at the back' restates the head; candle_2 is both the tallest and the backmost")
sec(H, "pronoun", R, first=101)
I("right, so you've got the red block now, yeah? put it on top of the green block, gently",
  place(HELD, on(O("block", "green"))),
  scene=S(o("block_1", 0.4, 0.0, "red", z=0.3), o("block_2", 0.7, 0.2, "green", receptacle=True),
          o("block_3", 0.7, -0.2, "blue"), held="block_1"),
  out=["block_2"], note="the red block is already held: 'put it' is a place of the held object")
sec(H, "politeness", R, first=101)
I("sorry to bother you again, but would you mind terribly putting the towel in the basket",
  put(O("towel"), in_(O("basket"))),
  scene=S(o("towel_1", 0.4, 0.1, size=(0.2, 0.15, 0.02)), o("towel_2", 0.4, -0.2, size=(0.2, 0.15, 0.02)),
          o("basket_1", 0.72, 0.0, receptacle=True)),
  out=["defer"], note="politeness consumed; two identical towels and nothing picks one: clarify")

# ------------------------------------------------------------------ more of both voices
sec(H, "plain", N, first=101)
I("give me banana please", pick(O("banana")),
  scene=S(o("banana_1", 0.5, 0.15), o("apple_1", 0.5, -0.15)), out=["banana_1"], note="article drop; one banana")
I("put apple in basket", put(O("apple"), in_(O("basket"))),
  scene=S(o("apple_1", 0.4, 0.15, "green"), o("pear_1", 0.4, -0.15), o("basket_1", 0.72, 0.0, receptacle=True)),
  out=["apple_1", "basket_1"], note="article drops; one apple")
I("bring the phone to me", pick(O("phone")),
  scene=S(o("phone_1", 0.5, 0.1, size=(0.15, 0.07, 0.01)), o("remote_1", 0.5, -0.2, size=(0.18, 0.05, 0.02))),
  out=["phone_1"], note="'bring X to me' = pick (handing over)")
sec(H, "plain", R, first=101)
I("okay, um, whenever you're ready, just put the cup on the coaster, no rush",
  put(O("cup"), on(O("coaster"))),
  scene=S(o("cup_1", 0.4, 0.15), o("glass_1", 0.4, -0.15), o("coaster_1", 0.72, 0.0, size=(0.1, 0.1, 0.01), receptacle=True)),
  out=["cup_1", "coaster_1"], note="'whenever you're ready' and 'no rush' are fillers; one cup, one coaster")
I("so yeah, I was thinking, could you maybe hand me the notebook", pick(O("notebook")),
  scene=S(o("notebook_1", 0.5, 0.1, size=(0.2, 0.15, 0.02)), o("pen_1", 0.5, -0.2, size=(0.14, 0.015, 0.015))),
  out=["notebook_1"], note="'I was thinking' and 'maybe' are hedges; hand me = pick")
sec(H, "middle", N, first=101)
I("take the bowl of middle", pick(O("bowl"), af=["middle"]),
  scene=S(*row("bowl", 3, colors=["white"] * 3)), out=["bowl_2"],
  note="'of middle' = in the middle; three white bowls in a row: bowl_2 in every frame")
sec(H, "comparative", N, first=101)
I("take the cup more big than the glass", pick(O("cup"), A("larger_than", O("glass"))),
  scene=S(o("glass_1", 0.6, 0.3, size=(0.07, 0.07, 0.12)), o("cup_1", 0.5, 0.0, size=(0.06, 0.06, 0.08)),
          o("cup_2", 0.5, -0.25, size=(0.1, 0.1, 0.13))), out=["cup_2"],
  note="'more big than' = larger than; cup_2 is larger than the glass, cup_1 smaller")
sec(H, "comparative", R, first=101)
I("so the box, the one that's smaller than the shoebox, could you grab that for me",
  pick(O("box"), A("smaller_than", O("shoebox"))),
  scene=S(o("shoebox_1", 0.65, 0.3, size=(0.32, 0.2, 0.12)), o("box_1", 0.5, 0.0, size=(0.1, 0.08, 0.08)),
          o("box_2", 0.5, -0.3, size=(0.4, 0.3, 0.2))), out=["box_1"],
  note="the restated head carries the comparative; box_1 is smaller than the shoebox")
sec(H, "frame-conflict", N, first=101)
I("the right bowl, right from your side and right from my side", pick(O("bowl"), af=["rightmost"], conflict=("robot", "user")),
  scene=S(o("bowl_1", 0.5, 0.25), o("bowl_2", 0.5, -0.25), user=True), out=["defer"],
  note="two frames for one 'right', and they disagree across the table: frame conflict, clarify")
sec(H, "coordination", N, first=101)
I("take the spoon and fork and put in the cup", put(O("spoon"), in_(O("cup"))), put(O("fork"), in_(O("cup"))),
  scene=S(o("spoon_1", 0.4, 0.2), o("fork_1", 0.4, 0.0), o("knife_1", 0.4, -0.2), o("cup_1", 0.72, 0.0, receptacle=True)),
  out=["spoon_1", "cup_1", "fork_1", "cup_1"], note="both utensils go in the one cup; the knife stays")
sec(H, "coordination", R, first=101)
I("um, the mug and the, uh, the plate, both of those go on the tray please",
  put(O("mug"), on(O("tray"))), put(O("plate"), on(O("tray"))),
  scene=S(o("mug_1", 0.4, 0.25), o("plate_1", 0.4, -0.05), o("bowl_1", 0.4, -0.3),
          o("tray_1", 0.75, 0.0, size=(0.45, 0.3, 0.03))),
  out=["mug_1", "tray_1", "plate_1", "tray_1"], note="'both of those' restates the two objects (no count)")
