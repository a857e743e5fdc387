"""Dev split, part J (session 3, P2): instructions written fresh, in styles the other dev
files do not use, to see how the parser does on language it was not tuned on: long
rambling spoken requests, one- and two-word requests, British / Indian / American
variants ("the far left hand side", "kindly keep ... in ..."), the object names people use
(tumbler, beaker, tin, carton), relative and reduced relative clauses, digits, hedges,
questions and quantity words. Programs written by hand from the schema and the README
conventions before the parser was run."""
# flake8: noqa
from build import I, sec
from kit import *

# --------------------------------------------------------------- rambling spoken requests
sec("dev", "politeness", "spoken")
I("okay so what I'd like you to do is pick up the tumbler that's on the left", pick(O("tumbler"), af=["leftmost"]))
I("right, so, um, could you grab the beaker for me", pick(O("beaker")))
I("so yeah if you could just pop the tin in the basket that would be brilliant", put(O("tin"), in_(O("basket"))))
I("would it be possible for you to set the tumbler down on the tray", put(O("tumbler"), on(O("tray"))))
I("I'd love it if you could pass me the beaker", pick(O("beaker")))
I("hmm, let me think, yeah, the jar, grab the jar", pick(O("jar")))

# --------------------------------------------------------------- very short
sec("dev", "plain", "terse")
I("mug", pick(O("mug")))
I("bowl pls", pick(O("bowl")), src="typed")
I("tin. basket.", put(O("tin"), in_(O("basket"))))
I("beaker to the tray", put(O("beaker"), on(O("tray"))))
I("the red one", pick(O("object", "red")))
I("jar please", pick(O("jar")))

# --------------------------------------------------------------- British / Indian / American variants
sec("dev", "verb", "non-native")
I("kindly keep the tumbler in the bowl", put(O("tumbler"), in_(O("bowl"))))
I("please do the needful and place the glass on the tray", put(O("glass"), on(O("tray"))))
I("kindly take out the cup from the basket", pick(O("cup"), in_(O("basket"))))
I("kindly put the carton inside the box", put(O("carton"), in_(O("box"))))
sec("dev", "verb", "spoken")
I("pop the tin in the basket", put(O("tin"), in_(O("basket"))))
I("stick the beaker on the shelf", put(O("beaker"), on(O("shelf"))))
I("chuck the can in the bin", put(O("can"), in_(O("bin"))))
I("could you fetch the mug off the tray", pick(O("mug"), on(O("tray"))))
I("lift the carton out of the crate", pick(O("carton"), in_(O("crate"))))
I("put the mug down on the table", put(O("mug"), on(O("table"))))

sec("dev", "region", "spoken")
I("the cup on the far left hand side", pick(O("cup"), af=["leftmost"]))
I("grab the tin on the right hand side", pick(O("tin"), af=["rightmost"]))
I("the tumbler at the back", pick(O("tumbler"), af=["backmost"]))
I("the mug in the middle, please", pick(O("mug"), af=["middle"]))

# --------------------------------------------------------------- relative clauses
sec("dev", "relation", "crowd")
I("the cup which is sitting next to the plate", pick(O("cup"), nxt(O("plate"))))
I("pick up the bowl sitting behind the mug", pick(O("bowl"), behind(O("mug"))))
I("grab the mug that's behind the kettle", pick(O("mug"), behind(O("kettle"))))
I("pick up the cup that is to the left of the plate", pick(O("cup"), left(O("plate"))))
I("grab me the tumbler that's in front of the jug", pick(O("tumbler"), front(O("jug"))))
I("the jar that's closest to the mug", pick(O("jar"), closest(O("mug"))))
I("the mug that's furthest from the bowl", pick(O("mug"), farthest(O("bowl"))))
I("pick up the cup beside the saucer", pick(O("cup"), nxt(O("saucer"))))
I("pick up the jar on top of the box", pick(O("jar"), on(O("box"))))
I("take the can lying underneath the tray", pick(O("can"), under(O("tray"))))
I("the beaker standing in the tray", pick(O("beaker"), in_(O("tray"))))
I("the tin which is placed on the plate", pick(O("tin"), on(O("plate"))))
I("put the mug which is on the left into the sink", put(O("mug"), in_(O("sink")), af=["leftmost"]))
I("can you put the lemon that's on the plate into the bowl?", put(O("lemon"), in_(O("bowl")), on(O("plate"))))
I("pick up the cup on the saucer that is on the tray", pick(O("cup"), on(O("saucer")), on(O("tray"), 0)))

sec("dev", "unparsed", "crowd")
I("grab the mug opposite the plate", pick(O("mug"), un=["opposite the plate"]))
I("grab the cup with the blue stripe", pick(O("cup"), un=["blue stripe"]))

# --------------------------------------------------------------- digits and quantity words
sec("dev", "plural", "typed")
I("put the 2 apples in the basket", put(O("apple", n=2), in_(O("basket"))))
I("pick up 3 blocks", pick(O("block", n=3)))
I("place 2 cups on the tray", put(O("cup", n=2), on(O("tray"))))
I("put all the spoons in the drawer", put(O("spoon", n="all"), in_(O("drawer"))))
I("put every block on the tray", put(O("block", n="all"), on(O("tray"))))
I("put each of the tins in the box", put(O("tin", n="all"), in_(O("box"))))
sec("dev", "ordinal", "typed")
I("the 2nd jar from the left", pick(O("jar"), af=[("leftmost", 2)]))
I("the third tin from the left-hand side", pick(O("tin"), af=[("leftmost", 3)]))
I("take the 1st cup on the right", pick(O("cup"), af=["rightmost"]))

# --------------------------------------------------------------- hedges, questions
sec("dev", "plain", "spoken")
I("grab the blue mug I think", pick(O("mug", "blue")))
I("I think the blue one", pick(O("object", "blue")))
I("probably the green tumbler", pick(O("tumbler", "green")))
I("can you pick up the red tin?", pick(O("tin", "red")))
I("would you mind putting the carton in the box?", put(O("carton"), in_(O("box"))))
I("could the jar go on the shelf?", put(O("jar"), on(O("shelf"))))
I("I need the jar", pick(O("jar")))
I("hand me that tin", pick(O("tin")))

# --------------------------------------------------------------- attributes, sizes, materials
sec("dev", "attribute", "crowd")
I("pick up the small tin", pick(O("tin", s="small")))
I("pick up the tiny beaker", pick(O("beaker", s="small")))
I("the big red tumbler on the right", pick(O("tumbler", "red", "large"), af=["rightmost"]))
I("pick the ceramic mug", pick(O("mug", m="ceramic")))
I("grab the glass jar", pick(O("jar", m="glass")))
I("the wooden bowl, not the plastic one", pick(O("bowl", m="wood", ex=[X(m="plastic")])))

# --------------------------------------------------------------- negation, exclusion, double negatives
sec("dev", "negation", "spoken")
I("not the mug, the cup", pick(O("cup", ex=[O("mug")])))
I("the cup that isn't on the plate", pick(O("cup"), on(O("plate"), neg=True)))
I("any cup that is not red", pick(O("cup", ex=[X("red")])))
I("do not put the knife in the sink", err=True)
I("don't grab the red mug", err=True)

# --------------------------------------------------------------- sequences, coordination, corrections
sec("dev", "coordination", "spoken")
I("pick up the mug and then put it in the sink", put(O("mug"), in_(O("sink"))))
I("first pick up the jar, then drop it in the basket", put(O("jar"), in_(O("basket"))))
I("put the can in the basket and the jar on the tray", put(O("can"), in_(O("basket"))), put(O("jar"), on(O("tray"))))
I("take the red block and the blue block", pick(O("block", "red")), pick(O("block", "blue")))
I("The tumbler. Put it in the bowl.", put(O("tumbler"), in_(O("bowl"))))
sec("dev", "correction", "spoken")
I("grab the green bottle, no, the yellow one", pick(O("bottle", "yellow")))
I("get the mug, actually the cup", pick(O("cup")))
