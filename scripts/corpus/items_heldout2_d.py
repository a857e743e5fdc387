"""Heldout2 split (session 4, untouched), part D: unparsed words, plain requests, verbs,
unsupported actions, pronouns, politeness, typos, cue scope, frame conflicts, comparatives,
self-corrections. Written from the schema and the README conventions only."""
# flake8: noqa
from build import I, sec
from kit import *

H = "heldout2"
two_cups = [o("cup_1", 0.45, 0.12), o("cup_2", 0.45, -0.12)]

# --------------------------------------------------------------- unparsed
sec(H, "unparsed", "asr")
I("grab the cup with the chip in it", pick(O("cup"), un=["chip in it"]), scene=S(*two_cups), out=["defer"],
  note="a damage description has no slot")
I("pick up the uh the warm mug", pick(O("mug"), un=["warm"]),
  scene=S(o("mug_1", 0.45, 0.12), o("mug_2", 0.45, -0.12)), out=["defer"], note="temperature has no attribute key")
I("pick up the cup that's facing the wrong way", pick(O("cup"), un=["facing the wrong way"]),
  scene=S(*two_cups), out=["defer"], note="an orientation has no slot")

sec(H, "unparsed", "elderly")
I("The cup with the little flowers on it", pick(O("cup"), un=["little flowers on it"]),
  scene=S(*two_cups), out=["defer"], note="a pattern: 'little' belongs to the reported span, not a size")
I("Could you fetch the spectacles with the gold frame", pick(O("spectacles"), un=["gold frame"]),
  scene=S(o("spectacles_1", 0.45, 0.12), o("spectacles_2", 0.45, -0.12)), out=["defer"],
  note="'gold' describes the frame, not the object's colour: reported with it")
I("The mug my grandson gave me, please", pick(O("mug"), un=["my grandson gave me"]),
  note="a history has no slot; the reduced relative clause is reported whole (from 'my', not a stop word)")

sec(H, "unparsed", "teen-chat")
I("grab the cup w the straw", pick(O("cup"), un=["straw"]), scene=S(*two_cups), out=["defer"], note="'w' = with")
I("get the bottle thats half empty", pick(O("bottle"), un=["half empty"]),
  scene=S(o("bottle_1", 0.45, 0.0)), out=["defer"], note="a single bottle, but unparsed words never execute")

sec(H, "unparsed", "warehouse")
I("grab the box labeled fragile", pick(O("box"), un=["labeled fragile"]),
  scene=S(o("box_1", 0.45, 0.12), o("box_2", 0.45, -0.12)), out=["defer"], note="a label text has no slot")
I("take the tote with the torn handle", pick(O("tote"), un=["torn handle"]),
  scene=S(o("tote_1", 0.45, 0.12), o("tote_2", 0.45, -0.12)), out=["defer"], note="damage to a part has no slot")
I("grab the damaged carton", pick(O("carton"), un=["damaged"]))
I("put the box on the pallet with the shipping label facing out", put(O("box"), on(O("pallet")), dun=["shipping label facing out"]),
  scene=S(o("box_1", 0.4, 0.15), o("pallet_1", 0.68, -0.15, size=(0.3, 0.3, 0.03), receptacle=True)),
  out=["box_1", "defer"], note="a placing manner on the place clause: the pick executes, the place does not")

sec(H, "unparsed", "second-language")
I("Take the cup which is full of water.", pick(O("cup"), un=["full of water"]), scene=S(*two_cups), out=["defer"],
  note="'which is' are function words; contents have no slot")

sec(H, "unparsed", "lab-tech")
I("grab the 250 ml beaker", pick(O("beaker"), un=["250 ml"]),
  scene=S(o("beaker_1", 0.45, 0.12), o("beaker_2", 0.45, -0.12)), out=["defer"], note="a volume has no attribute key")
I("pass me the flask with the blue liquid", pick(O("flask"), un=["blue liquid"]),
  scene=S(o("flask_1", 0.45, 0.12, "blue"), o("flask_2", 0.45, -0.12, "white")), out=["defer"],
  note="'blue' describes the contents, not the flask: reported, even though the detector calls flask_1 blue")
I("grab the sterile pipette", pick(O("pipette"), un=["sterile"]))

sec(H, "unparsed", "kitchen")
I("hand me the sharp knife", pick(O("knife"), un=["sharp"]),
  scene=S(o("knife_1", 0.45, 0.12), o("knife_2", 0.45, -0.12)), out=["defer"], note="sharpness has no key")
I("grab the pot that's boiling", pick(O("pot"), un=["boiling"]))
I("put the egg in the bowl with the flour", put(O("egg"), in_(O("bowl")), dun=["flour"]),
  scene=S(o("egg_1", 0.4, 0.15), o("bowl_1", 0.65, 0.1), o("bowl_2", 0.65, -0.2)), out=["egg_1", "defer"],
  note="'with the flour' qualifies the bowl: the place clause carries the span")

sec(H, "unparsed", "crowd")
I("pick the block with the letter A on it", pick(O("block"), un=["letter A on it"]),
  scene=S(o("block_1", 0.45, 0.12), o("block_2", 0.45, -0.12)), out=["defer"], note="a printed letter has no slot")
I("pick up the tipped over mug", pick(O("mug"), un=["tipped over"]),
  scene=S(o("mug_1", 0.45, 0.12), o("mug_2", 0.45, -0.12)), out=["defer"], note="a pose has no slot")
I("put the book on the shelf spine out", put(O("book"), on(O("shelf")), dun=["spine out"]),
  scene=S(o("book_1", 0.4, 0.15), o("shelf_1", 0.68, -0.15, size=(0.3, 0.2, 0.1), receptacle=True, graspable=False)),
  out=["book_1", "defer"], note="a placing manner: the place does not execute")

# --------------------------------------------------------------- plain
sec(H, "plain", "asr")
I("okay put the lemon in the basket", put(O("lemon"), in_(O("basket"))),
  scene=S(o("lemon_1", 0.4, 0.15), o("lime_1", 0.4, -0.05), o("basket_1", 0.65, -0.2)), out=["lemon_1", "basket_1"],
  note="'okay' is a filler; the lime is a look-alike distractor")
I("put the remote on the couch", put(O("remote"), on(O("couch"))))

sec(H, "plain", "elderly")
I("Would you be so kind as to put the teapot on the tray", put(O("teapot"), on(O("tray"))),
  scene=S(o("teapot_1", 0.4, 0.15), o("kettle_1", 0.4, -0.1), o("tray_1", 0.65, -0.2)), out=["teapot_1", "tray_1"],
  note="'would you be so kind as to' is politeness")

sec(H, "plain", "teen-chat")
I("put the mug on the coaster", put(O("mug"), on(O("coaster"))),
  scene=S(o("mug_1", 0.4, 0.15), o("coaster_1", 0.6, -0.15, size=(0.1, 0.1, 0.01), receptacle=True)),
  out=["mug_1", "coaster_1"], note="plain put")

sec(H, "plain", "warehouse")
I("put the tote on the cart", put(O("tote"), on(O("cart"))),
  scene=S(o("tote_1", 0.4, 0.15), o("box_1", 0.4, -0.05), o("cart_1", 0.68, -0.2, size=(0.3, 0.2, 0.05), receptacle=True)),
  out=["tote_1", "cart_1"], note="plain put; the box is a distractor")

sec(H, "plain", "second-language")
I("Put cup in sink.", put(O("cup"), in_(O("sink"))),
  scene=S(o("cup_1", 0.4, 0.15), o("sink_1", 0.68, -0.2, size=(0.3, 0.25, 0.12), receptacle=True, graspable=False)),
  out=["cup_1", "sink_1"], note="article drops")

sec(H, "plain", "lab-tech")
I("put the beaker on the hot plate", put(O("beaker"), on(O("hot plate"))),
  scene=S(o("beaker_1", 0.4, 0.15), o("hot-plate_1", 0.65, -0.2, size=(0.2, 0.2, 0.06), receptacle=True,
          graspable=False), o("plate_1", 0.65, 0.2)), out=["beaker_1", "hot-plate_1"],
  note="'hot plate' is a whole name; the dinner plate is wrong")

sec(H, "plain", "kitchen")
I("put the tomato on the cutting board", put(O("tomato"), on(O("cutting board"))),
  scene=S(o("tomato_1", 0.4, 0.15), o("apple_1", 0.4, -0.05), o("cutting-board_1", 0.65, -0.2, size=(0.3, 0.2, 0.02),
          receptacle=True)), out=["tomato_1", "cutting-board_1"], note="the apple is a near-category distractor")

# --------------------------------------------------------------- verbs
sec(H, "verb", "asr")
I("fetch me the stapler", pick(O("stapler")),
  scene=S(o("stapler_1", 0.45, 0.12), o("tape_1", 0.45, -0.12)), out=["stapler_1"], note="'fetch me' = pick")
sec(H, "verb", "elderly")
I("Hand the jam jar over to me, would you?", pick(O("jam jar")),
  scene=S(o("jam-jar_1", 0.45, 0.12), o("honey-jar_1", 0.45, -0.12)), out=["jam-jar_1"],
  note="handing over is the pick itself")
sec(H, "verb", "warehouse")
I("grab the tote and set it on the cart", pick(O("tote")), place(HELD, on(O("cart"))),
  scene=S(o("tote_1", 0.4, 0.15), o("cart_1", 0.68, -0.2, size=(0.3, 0.2, 0.05), receptacle=True)),
  out=["tote_1", "cart_1"], note="grab + set")
I("relocate the box to the shelf", put(O("box"), on(O("shelf"))),
  scene=S(o("box_1", 0.4, 0.15), o("shelf_1", 0.68, -0.2, size=(0.3, 0.2, 0.1), receptacle=True, graspable=False)),
  out=["box_1", "shelf_1"], note="'relocate' = move; a shelf is a support: 'to' = on")
sec(H, "verb", "second-language")
I("Bring the apple to the plate.", put(O("apple"), on(O("plate"))),
  scene=S(o("apple_1", 0.4, 0.15), o("plate_1", 0.65, -0.15)), out=["apple_1", "plate_1"],
  note="'bring X to Y' with a destination = put; a plate is a support")
sec(H, "verb", "lab-tech")
I("transfer the beaker to the tray", put(O("beaker"), on(O("tray"))),
  scene=S(o("beaker_1", 0.4, 0.15), o("tray_1", 0.65, -0.15)), out=["beaker_1", "tray_1"], note="'transfer' = move")
sec(H, "verb", "kitchen")
I("move the pan off the stove onto the counter", pick(O("pan"), on(O("stove"))), place(HELD, on(O("counter"))),
  scene=S(o("stove_1", 0.55, 0.2, graspable=False), o("pan_1", 0.55, 0.2, z=0.075, size=(0.25, 0.25, 0.05)),
          o("pan_2", 0.4, -0.25, size=(0.25, 0.25, 0.05)),
          o("counter_1", 0.7, -0.2, size=(0.3, 0.3, 0.05), receptacle=True, graspable=False)),
  out=["pan_1", "counter_1"], note="'off Y' with Y a support: the pan on the stove")
I("lift the pot off the burner", pick(O("pot"), on(O("burner"))))
sec(H, "verb", "teen-chat")
I("gimme the scissors", pick(O("scissors")),
  scene=S(o("scissors_1", 0.45, 0.12), o("knife_1", 0.45, -0.12)), out=["scissors_1"], note="'gimme' = give me")

# --------------------------------------------------------------- unsupported actions
sec(H, "verb-unsupported", "asr")
I("uh open the fridge", err=True)
I("put the pot on the stove and turn the burner on", put(O("pot"), on(O("stove"))), top=["turn the burner on"],
  scene=S(o("pot_1", 0.4, 0.15), o("stove_1", 0.65, -0.15, graspable=False)), out=["pot_1", "stove_1"],
  note="the unsupported clause after a supported one is a top-level span; the put does not depend on it")
sec(H, "verb-unsupported", "elderly")
I("Could you switch the kettle on for me", err=True, scene=S(o("kettle_1", 0.5, 0.0)), out=["defer"],
  note="switching on is not pick and place")
sec(H, "verb-unsupported", "teen-chat")
I("flip the pancake over", err=True)
sec(H, "verb-unsupported", "warehouse")
I("scan the box", err=True, scene=S(o("box_1", 0.5, 0.0)), out=["defer"], note="scanning is not pick and place")
I("tape the box shut", err=True)
sec(H, "verb-unsupported", "second-language")
I("Please make open the drawer.", err=True, note="'make open' = open")
sec(H, "verb-unsupported", "lab-tech")
I("swirl the flask gently", err=True, scene=S(o("flask_1", 0.5, 0.0)), out=["defer"], note="swirling is not pick and place")
I("unscrew the lid of the jar", err=True)
sec(H, "verb-unsupported", "kitchen")
I("crack the egg into the bowl", err=True, scene=S(o("egg_1", 0.4, 0.1), o("bowl_1", 0.6, -0.1)), out=["defer"],
  note="cracking is not pick and place")
I("stir the soup", err=True)
sec(H, "verb-unsupported", "crowd")
I("wipe the spill next to the mug", err=True)

# --------------------------------------------------------------- pronouns / held
held_b = [o("beaker_1", 0.3, 0.0, z=0.3), o("tray_1", 0.6, 0.2), o("bin_1", 0.6, -0.2, size=(0.3, 0.25, 0.2))]
sec(H, "pronoun", "asr")
I("put it in the bin", place(HELD, in_(O("bin"))), scene=S(*held_b, held="beaker_1"), out=["bin_1"],
  note="'it' = the held beaker")
sec(H, "pronoun", "elderly")
I("Put what you're holding down on the tray, please", place(HELD, on(O("tray"))),
  scene=S(*held_b, held="beaker_1"), out=["tray_1"], note="the held object")
sec(H, "pronoun", "teen-chat")
I("drop it in the box", place(HELD, in_(O("box"))),
  scene=S(o("can_1", 0.3, 0.0, z=0.3), o("box_1", 0.6, -0.1, size=(0.2, 0.2, 0.1)), held="can_1"), out=["box_1"],
  note="the held can")
sec(H, "pronoun", "warehouse")
I("set the thing you're holding on the pallet", place(HELD, on(O("pallet"))),
  scene=S(o("box_1", 0.3, 0.0, z=0.3), o("pallet_1", 0.65, -0.1, size=(0.3, 0.3, 0.03), receptacle=True), held="box_1"),
  out=["pallet_1"], note="the held box")
sec(H, "pronoun", "second-language")
I("The thing in your hand, put it in the basket.", place(HELD, in_(O("basket"))),
  scene=S(o("apple_1", 0.3, 0.0, z=0.3), o("basket_1", 0.65, -0.1), held="apple_1"), out=["basket_1"],
  note="fronted held object")
sec(H, "pronoun", "lab-tech")
I("put the grasped beaker on the tray", place(HELD, on(O("tray"))), scene=S(*held_b, held="beaker_1"),
  out=["tray_1"], note="'the grasped beaker' = the held object")
sec(H, "pronoun", "kitchen")
I("grab the ladle and set it on the rack", pick(O("ladle")), place(HELD, on(O("rack"))),
  scene=S(o("ladle_1", 0.4, 0.15), o("spoon_1", 0.4, -0.05), o("rack_1", 0.65, -0.2)), out=["ladle_1", "rack_1"],
  note="'it' = the ladle just grabbed")

# --------------------------------------------------------------- politeness
sec(H, "politeness", "elderly")
I("Oh, would you be a dear and pass me the sugar bowl", pick(O("sugar bowl")),
  scene=S(o("sugar-bowl_1", 0.45, 0.12), o("bowl_1", 0.45, -0.12)), out=["sugar-bowl_1"],
  note="'oh', 'would you be a dear and' are politeness")
I("If it's no trouble, I'd like the blue teacup, thank you", pick(O("teacup", "blue")),
  scene=S(o("teacup_1", 0.45, 0.12, "blue"), o("teacup_2", 0.45, -0.12, "white")), out=["teacup_1"],
  note="'I'd like' = pick; the rest is politeness")
sec(H, "politeness", "second-language")
I("Please, you can take the red apple?", pick(O("apple", "red")),
  scene=S(o("apple_1", 0.45, 0.12, "red"), o("apple_2", 0.45, -0.12, "green")), out=["apple_1"],
  note="a question = the command it asks for")
sec(H, "politeness", "teen-chat")
I("could u pls grab the charger thx", pick(O("charger")),
  scene=S(o("charger_1", 0.45, 0.12), o("phone_1", 0.45, -0.12)), out=["charger_1"], note="chat politeness")
sec(H, "politeness", "warehouse")
I("hey, grab the blue tote for me, thanks", pick(O("tote", "blue")),
  scene=S(o("tote_1", 0.45, 0.12, "blue"), o("tote_2", 0.45, -0.12, "gray")), out=["tote_1"], note="politeness consumed")
sec(H, "politeness", "asr")
I("hey robot please put the cup on the tray thank you", put(O("cup"), on(O("tray"))),
  scene=S(o("cup_1", 0.4, 0.12), o("tray_1", 0.65, -0.15)), out=["cup_1", "tray_1"], note="politeness consumed")

# --------------------------------------------------------------- typos
sec(H, "typo", "teen-chat")
I("grab teh yelow cup", pick(O("cup", "yellow")),
  scene=S(o("cup_1", 0.45, 0.12, "yellow"), o("cup_2", 0.45, -0.12, "red")), out=["cup_1"], note="typos corrected")
I("put teh spoon in teh bowl", put(O("spoon"), in_(O("bowl"))),
  scene=S(o("spoon_1", 0.4, 0.12), o("bowl_1", 0.65, -0.15)), out=["spoon_1", "bowl_1"], note="typos corrected")
sec(H, "typo", "second-language")
I("Take the bottel and put in the baskett.", put(O("bottle"), in_(O("basket"))),
  scene=S(o("bottle_1", 0.4, 0.12), o("basket_1", 0.65, -0.15)), out=["bottle_1", "basket_1"],
  note="typos corrected; 'put in' without 'it'")
sec(H, "typo", "warehouse")
I("grab the secnd box from the rigth", pick(O("box"), af=[("rightmost", 2)]),
  scene=S(*row("box", 4), cam=False), out=["box_3"], note="typos corrected; from the robot's right: 4, 3")

# --------------------------------------------------------------- cue scope
sec(H, "cue-scope", "asr")
I("from your point of view grab the left cup and put it on the right plate",
  pick(O("cup"), af=["leftmost"], cue="robot"), place(HELD, on(O("plate")), af=["rightmost"], cue="robot"),
  scene=S(o("cup_1", 0.4, 0.15), o("cup_2", 0.4, -0.15), o("plate_1", 0.68, 0.2), o("plate_2", 0.68, -0.2)),
  out=["cup_1", "plate_2"], note="the sentence cue covers both primitives: robot left = +y, right = -y")
sec(H, "cue-scope", "elderly")
I("From where I'm sitting, the cup on the left goes on the tray",
  pick(O("cup"), af=["leftmost"], cue="user"), place(HELD, on(O("tray")), cue="user"),
  scene=S(o("cup_1", 0.4, 0.15), o("cup_2", 0.4, -0.15), o("tray_1", 0.68, 0.0)), out=["cup_2", "tray_1"],
  note="the user across the table: their left = -y")
sec(H, "cue-scope", "warehouse")
I("pick the left tote and put it behind the box, from the camera's view",
  pick(O("tote"), af=["leftmost"], cue="camera"), place(HELD, behind(O("box")), cue="camera"),
  scene=S(o("tote_1", 0.5, 0.2), o("tote_2", 0.5, -0.2), o("box_1", 0.45, 0.0)), out=["tote_2", "box_1"],
  note="a cue at the end is sentence-level; camera left = -y")
sec(H, "cue-scope", "second-language")
I("In my view, take the right bottle and put it in front of the glass.",
  pick(O("bottle"), af=["rightmost"], cue="user"), place(HELD, front(O("glass")), cue="user"),
  scene=S(o("bottle_1", 0.45, 0.2), o("bottle_2", 0.45, -0.2), o("glass_1", 0.55, 0.0)), out=["bottle_1", "glass_1"],
  note="user across: their right = +y")
sec(H, "cue-scope", "teen-chat")
I("from ur side grab the bowl on the left n put it next 2 the plate",
  pick(O("bowl"), af=["leftmost"], cue="robot"), place(HELD, nxt(O("plate")), cue="robot"),
  scene=S(o("bowl_1", 0.45, 0.2), o("bowl_2", 0.45, -0.2), o("plate_1", 0.68, 0.0)), out=["bowl_1", "plate_1"],
  note="'ur side' = your side: robot")

# --------------------------------------------------------------- frame conflicts
sec(H, "frame-conflict", "asr")
I("grab the cup on my left from your point of view", pick(O("cup"), af=["leftmost"], conflict=["user", "robot"]),
  scene=S(*two_cups), out=["defer"], note="my left vs your point of view: clarify the frame")
sec(H, "frame-conflict", "teen-chat")
I("grab the left 1 from my pov but ur left", pick(O("object"), af=["leftmost"], conflict=["user", "robot"]),
  scene=S(o("cup_1", 0.45, 0.15), o("ball_1", 0.45, -0.15)), out=["defer"], note="two cues in one phrase")
sec(H, "frame-conflict", "crowd")
I("from the camera's view, take the mug on my right", pick(O("mug"), af=["rightmost"], conflict=["camera", "user"]))

# --------------------------------------------------------------- comparatives
sec(H, "comparative", "second-language")
I("The bottle more tall, take it.", pick(O("bottle"), af=["tallest"]),
  scene=S(o("bottle_1", 0.45, 0.12, size=(0.07, 0.07, 0.18)), o("bottle_2", 0.45, -0.12, size=(0.07, 0.07, 0.27))),
  out=["bottle_2"], note="'more tall' = the taller one")
sec(H, "comparative", "elderly")
I("Pass me the bigger of the two jugs", pick(O("jug"), af=["largest"]),
  scene=S(o("jug_1", 0.45, 0.12, size=(0.1, 0.1, 0.15)), o("jug_2", 0.45, -0.12, size=(0.13, 0.13, 0.2))),
  out=["jug_2"], note="the bigger of two = largest")
sec(H, "comparative", "warehouse")
I("grab the box that's smaller than the tote", pick(O("box"), A("smaller_than", O("tote"))),
  scene=S(o("tote_1", 0.7, 0.15, size=(0.4, 0.3, 0.25)), o("box_1", 0.35, 0.2, size=(0.2, 0.15, 0.1)),
          o("box_2", 0.35, -0.25, size=(0.45, 0.35, 0.3))), out=["box_1"], note="volumes: box_1 3 l, tote 30 l, box_2 47 l")
sec(H, "comparative", "kitchen")
I("grab the pot that is taller than the kettle", pick(O("pot"), A("taller_than", O("kettle"))),
  scene=S(o("kettle_1", 0.65, 0.0, size=(0.15, 0.15, 0.2)), o("pot_1", 0.4, 0.15, size=(0.2, 0.2, 0.12)),
          o("pot_2", 0.4, -0.15, size=(0.18, 0.18, 0.26))), out=["pot_2"], note="heights .12 and .26 vs the kettle's .2")
sec(H, "comparative", "teen-chat")
I("the smaller 1 of the 2 mugs", pick(O("mug"), af=["smallest"]),
  scene=S(o("mug_1", 0.45, 0.12, size=(0.08, 0.08, 0.09)), o("mug_2", 0.45, -0.12, size=(0.1, 0.1, 0.12))),
  out=["mug_1"], note="'of the 2' adds no count")
sec(H, "comparative", "lab-tech")
I("hand me the taller graduated cylinder", pick(O("graduated cylinder"), af=["tallest"]),
  scene=S(o("graduated-cylinder_1", 0.45, 0.12, size=(0.05, 0.05, 0.3)),
          o("graduated-cylinder_2", 0.45, -0.12, size=(0.04, 0.04, 0.2))), out=["graduated-cylinder_1"],
  note="the taller of two")

# --------------------------------------------------------------- self-corrections
sec(H, "correction", "asr")
I("grab the red cup no wait the green cup", pick(O("cup", "green")),
  scene=S(o("cup_1", 0.45, 0.12, "red"), o("cup_2", 0.45, -0.12, "green")), out=["cup_2"],
  note="the later phrase replaces the retracted one")
I("put the fork sorry the spoon in the drawer", put(O("spoon"), in_(O("drawer"))),
  scene=S(o("fork_1", 0.4, 0.15), o("spoon_1", 0.4, -0.05), o("drawer_1", 0.68, -0.2, receptacle=True, graspable=False)),
  out=["spoon_1", "drawer_1"], note="retracted 'the fork'")
sec(H, "correction", "second-language")
I("Take the lemon, ah no, the lime.", pick(O("lime")),
  scene=S(o("lemon_1", 0.45, 0.12), o("lime_1", 0.45, -0.12)), out=["lime_1"], note="self-correction")
sec(H, "correction", "elderly")
I("Hand me the salt shaker, oh I mean the pepper shaker", pick(O("pepper shaker")),
  scene=S(o("salt-shaker_1", 0.45, 0.12), o("pepper-shaker_1", 0.45, -0.12)), out=["pepper-shaker_1"],
  note="'I mean' corrects")
