"""Dev split, part I (session 3): the classes of language fixed from the old test split's
misses, each said again in other words, so that every class is tested in dev: ordinals
said as numbers or counted from an end, analytic superlatives and comparatives,
multi-word exclusions, lists of three, telegraphic (chat) style, ellipsis with "also" /
"likewise", self-corrections, formal openers, verbs of moving oneself, postposed held
objects, viewpoint conflicts, colour / material words, destinations the program cannot
carry."""
# flake8: noqa
from build import I, sec
from kit import *

# --------------------------------------------------------------- ordinals said as numbers / counted
sec("dev", "ordinal", "typed")
I("grab mug number three from the right", pick(O("mug"), af=[("rightmost", 3)]),
  scene=S(*row("mug", 4), cam=False), out=["mug_2"], note="from the robot's right: mug_4, mug_3, mug_2")
I("pick the plate that is fourth counting from the left", pick(O("plate"), af=[("leftmost", 4)]),
  scene=S(*row("plate", 5, dy=-0.15), cam=False), out=["plate_4"])
I("take the 2nd-from-right glass", pick(O("glass"), af=[("rightmost", 2)]))
I("get the penultimate can on the left", pick(O("can"), af=[("leftmost", 2)]),
  note="'penultimate ... on the left': second from the left end, as 'second to last ... on the right'")
I("grab the next-to-last cup from the right", pick(O("cup"), af=[("leftmost", 2)]),
  note="counted from the right, the next to last is the second from the left")
I("pick up the last but one bowl", pick(O("bowl"), af=[("last", 2)]))
I("second plate, right", pick(O("plate"), af=[("rightmost", 2)]), note="the end said after the rank")
I("block four from left. take", pick(O("block"), af=[("leftmost", 4)]), note="telegraphic: the verb comes last")
I("fetch the fifth bottle starting from my left", pick(O("bottle"), af=[("leftmost", 5)], cue="user"))

# --------------------------------------------------------------- superlatives and comparatives, analytic
sec("dev", "superlative", "spoken")
I("uh the nearest bottle to you, grab it", pick(O("bottle"), af=["frontmost"], cue="robot"),
  scene=S(*col("bottle", 3)), out=["bottle_1"])
I("get me the most far cup from the plate", pick(O("cup"), farthest(O("plate"))))
I("the most big apple, pick it up", pick(O("apple"), af=["largest"]))

sec("dev", "comparative", "typed")
I("pick the bowl that is more small than the plate", pick(O("bowl"), A("smaller_than", O("plate"))))
I("whichever of the two mugs is bigger, take that one", pick(O("mug"), af=["largest"]),
  scene=S(o("mug_1", 0.45, 0.15, size=(0.08, 0.08, 0.1)), o("mug_2", 0.45, -0.15, size=(0.11, 0.11, 0.12))),
  out=["mug_2"])
I("grab the taller bottle of the two", pick(O("bottle"), af=["tallest"]))
I("take the cup which is the smallest", pick(O("cup"), af=["smallest"]))

# --------------------------------------------------------------- exclusions, other phrasings
sec("dev", "exclusion", "crowd")
I("grab any plate except for the blue one", pick(O("plate", ex=[X("blue")])),
  scene=S(o("plate_1", 0.5, 0.2, "blue"), o("plate_2", 0.5, -0.2, "white")), out=["plate_2"])
I("take a spoon, apart from the metal one", pick(O("spoon", ex=[X(m="metal")])))
I("pick whichever apple isn't green", pick(O("apple", ex=[X("green")])),
  scene=S(o("apple_1", 0.45, 0.15, "green"), o("apple_2", 0.45, -0.15, "red")), out=["apple_2"])
I("get the knife instead of the fork", pick(O("knife", ex=[O("fork")])))
I("cup, any but red", pick(O("cup", ex=[X("red")])), src="typed")
I("take the bowl that is neither white nor black", pick(O("bowl", ex=[X("white"), X("black")])))
I("pick the mug, but not the one next to the kettle", pick(O("mug"), nxt(O("kettle"), neg=True)))

sec("dev", "negation", "spoken")
I("not this one, the red mug", pick(O("mug", "red", other=True)),
  note="'not this one': not the object just pointed at (other)")

# --------------------------------------------------------------- coordination, lists of three
sec("dev", "coordination", "benchmark-paraphrase")
I("put the fork, the knife and the spoon in the drawer", put(O("fork"), in_(O("drawer"))),
  put(O("knife"), in_(O("drawer"))), put(O("spoon"), in_(O("drawer"))))
I("place the salt shaker and the pepper shaker and the bbq sauce on the tray",
  put(O("salt shaker"), on(O("tray"))), put(O("pepper shaker"), on(O("tray"))), put(O("bbq sauce"), on(O("tray"))))
I("lemon and lime in bowl", put(O("lemon"), in_(O("bowl"))), put(O("lime"), in_(O("bowl"))), src="typed",
  note="telegraphic: no article, no verb, an in-phrase: a place")
I("grab the green and the yellow block", pick(O("block", "green")), pick(O("block", "yellow")),
  note="the noun said once for both")

sec("dev", "plural", "typed")
I("put the both cup on the tray", put(O("cup", n=2), on(O("tray"))), note="'the both' with a singular noun")

# --------------------------------------------------------------- ellipsis
sec("dev", "ellipsis", "spoken")
I("put the mug on the shelf and also the bowl", put(O("mug"), on(O("shelf"))), pick(O("bowl")),
  place(HELD, on(DEST)))
I("put the apple in the basket and the banana likewise", put(O("apple"), in_(O("basket"))), pick(O("banana")),
  place(HELD, in_(DEST)))
I("set the cup on the saucer, and the spoon, um, just behind it", put(O("cup"), on(O("saucer"))),
  pick(O("spoon")), place(HELD, behind(DEST)))

# --------------------------------------------------------------- regions, telegraphic
sec("dev", "region", "typed")
I("put the jar at the edge of the table", place(O("jar"), on(O("table")), un=["edge"]),
  note="which edge is not said: the table, and 'edge' reported")
I("bowl, front right corner", put(O("bowl"), on(T("front_right"))), note="telegraphic: the region is the destination")
I("apple, basket", put(O("apple"), in_(O("basket"))), cls="plain", note="telegraphic: object, then where it goes")

# --------------------------------------------------------------- verbs
sec("dev", "verb", "spoken")
I("head over to the yellow cup and grab it", pick(O("cup", "yellow")))
I("navigate to the red bowl and lift it", pick(O("bowl", "red")))
I("reach for the bottle on the left", pick(O("bottle"), af=["leftmost"]))

sec("dev", "politeness", "benchmark-paraphrase")
I("Kindly proceed to place the cup in the sink.", put(O("cup"), in_(O("sink"))))
I("You are asked to retrieve the smallest spoon.", pick(O("spoon"), af=["smallest"]))

# --------------------------------------------------------------- the held object said after the noun
sec("dev", "pronoun", "benchmark-paraphrase")
I("place the item currently grasped on the plate", place(HELD, on(O("plate"))))
I("put the thing that is being held into the box", place(HELD, in_(O("box"))))

# --------------------------------------------------------------- viewpoints in conflict
sec("dev", "frame-conflict", "spoken")
I("from my side, take the cup on the left as seen by the robot", pick(O("cup"), af=["leftmost"],
                                                                       conflict=["user", "robot"]))
I("pick the plate to the left of the bowl, your left, from my perspective",
  pick(O("plate"), left(O("bowl")), conflict=["robot", "user"]), note="'your left' restates the relation's side")

sec("dev", "cue-scope", "typed")
I("grab the mug on the right for you", pick(O("mug"), af=["rightmost"], cue="robot"),
  note="'for you' with a side: the robot's viewpoint")

# --------------------------------------------------------------- self-corrections
sec("dev", "correction", "spoken")
I("grab the blue cup, I mean the green one", pick(O("cup", "green")),
  scene=S(o("cup_1", 0.45, 0.15, "blue"), o("cup_2", 0.45, -0.15, "green")), out=["cup_2"])
I("take the bowl, sorry, the plate", pick(O("plate")))
I("put it on the tray, actually the plate", place(HELD, on(O("plate"))))
I("pick the big spoon, no, the small one", pick(O("spoon", s="small")))
I("hand me the fork, no the knife", pick(O("knife")))

# --------------------------------------------------------------- not representable: reported
sec("dev", "unparsed", "spoken")
I("put the bottle back where you found it", pick(O("bottle"), un=["put", "back where you found it"]),
  note="a remembered place has no slot: the pick stays, the place is reported")
I("take the mug with the crack on the handle", pick(O("mug"), un=["crack on the handle"]))
I("grab the dusty jar", pick(O("jar"), un=["dusty"]))
I("place the cup in its usual place", pick(O("cup"), un=["place#1", "usual place"]),
  note="spans start at a content word (corpus README)")

# --------------------------------------------------------------- colour, shade and material words
sec("dev", "attribute", "crowd")
I("grab the navy blue mug", pick(O("mug", "blue")))
I("pick up the cream bowl", pick(O("bowl", "white")))
I("take the maroon towel", pick(O("towel", "maroon")))
I("get the turquoise cup", pick(O("cup", "teal")))
I("pick the lavender sponge", pick(O("sponge", "purple")))
I("grab the beige box", pick(O("box", "beige")))
I("take the wicker basket", pick(O("basket", m="wicker")))
I("pick up the stainless steel pot", pick(O("pot", m="metal")))
I("get the miniature car", pick(O("car", s="small")))

sec("dev", "typo", "typed")
I("put the tomto in the bowl", put(O("tomato"), in_(O("bowl"))))
I("grab the spatla", pick(O("spatula")))

sec("dev", "multiword", "benchmark-paraphrase")
I("grab the paper towel", pick(O("paper towel")))
I("fetch the bottle of tomato sauce", pick(O("tomato sauce")), note="a lexicon name said with 'of'")

sec("dev", "relation", "typed")
I("take the cup on left of the plate", pick(O("cup"), left(O("plate"))), note="no article before 'left'")
I("get the fork what is next to the plate", pick(O("fork"), nxt(O("plate"))))

# --------------------------------------------------------------- word order of other speakers, recipients
sec("dev", "plain", "typed")
I("the plate white take please", pick(O("plate", "white")), note="the colour after the noun, the verb last")
I("mug green put on the tray", put(O("mug", "green"), on(O("tray"))))
I("place on the shelf the blue box", put(O("box", "blue"), on(O("shelf"))), note="the object after its destination")
I("the apple, it should go in the bowl", put(O("apple"), in_(O("bowl"))))
I("take the spoon of the right", pick(O("spoon"), af=["rightmost"]), note="'of the right' for 'on the right'")

sec("dev", "verb", "spoken")
I("bring the remote to me", pick(O("remote")), note="'to me' after a giving verb is the recipient")
I("could you pass to me the salt shaker", pick(O("salt shaker")))

sec("dev", "superlative", "crowd")
I("the can that is third nearest to the plate", pick(O("can"), closest(O("plate"), rank=3)))
I("grab the green bottle thing", pick(O("bottle", "green")), note="'thing' after a noun adds nothing")

sec("dev", "unparsed", "typed")
I("put the jar back where it came from", pick(O("jar"), un=["put", "back where it came from"]),
  note="a remembered place has no slot")
I("the plate closest to the edge of the table", pick(O("plate"), un=["closest to the edge of the table"]),
  note="closest to an unnamed part of the table: reported, not a place on the table")

# --------------------------------------------------------------- fragments: appositions, verbless sequences, generic plurals
sec("dev", "plain", "spoken")
I("the jar, the small one, the one by the sink, lift it", pick(O("jar", s="small"), near(O("sink"))),
  note="appositions between the phrase and the verb describe it")
I("first the plate then the cup", pick(O("plate")), pick(O("cup")), note="a verbless sequence: a pick each")
I("the green cup, the yellow one", pick(O("cup", "green"), un=["yellow one"]),
  note="a clashing colour is not merged into the phrase: reported")
I("take everything on the tray", pick(O("object", n="all"), on(O("tray"))))

sec("dev", "politeness", "benchmark-paraphrase")
I("It is requested that the green bowl be placed upon the tray.", put(O("bowl", "green"), on(O("tray"))),
  note="formal passive with a that-clause opener")
I("Please ensure that the spoon is put in the drawer.", put(O("spoon"), in_(O("drawer"))))
