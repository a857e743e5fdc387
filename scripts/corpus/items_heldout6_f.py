"""heldout6, part F (author F9, ids 101-199 of each class): plain items in the four voices of
part D, so that about a quarter of part D-F is plain. Conventions as in items_heldout6_d.py's
docstring.
"""

from __future__ import annotations

from build import I, sec
from kit import *  # noqa: F401,F403

H = "heldout6"
CR = "crowd-3"
BP = "benchmark-paraphrase-5"
TC = "terse-command"
NN = "non-native-2"

sec(H, "plain", CR, first=101)
I("purple block", pick(O("block", c="purple")),
  scene=S(o("block_1", 0.45, 0.25, "purple"), o("block_2", 0.45, 0.05, "orange"), o("block_3", 0.6, -0.15, "orange")),
  out=["block_1"], note="bare crowd phrase; one purple block")
I("take the black marker pls", pick(O("marker", c="black")),
  scene=S(o("marker_1", 0.5, 0.2, "black"), o("marker_2", 0.5, 0.0, "red"), o("marker_3", 0.5, -0.2, "blue")),
  out=["marker_1"], note="three markers, one black")
I("The orange colored bowl", pick(O("bowl", c="orange")),
  scene=S(o("bowl_1", 0.5, 0.2, "white"), o("bowl_2", 0.5, -0.1, "orange")),
  out=["bowl_2"], note="'orange colored' = colour orange")
I("the white cup", pick(O("cup", c="white")),
  scene=S(o("cup_1", 0.45, 0.25, "white"), o("cup_2", 0.45, 0.0, "white"), o("cup_3", 0.6, -0.2, "red")),
  out=["defer"], note="under-specified: two white cups")
I("grab the jar made of glass", pick(O("jar", m="glass")),
  scene=S(o("jar_1", 0.5, 0.2, material="glass"), o("jar_2", 0.5, -0.1, material="plastic")),
  out=["jar_1"], note="'made of glass' = material glass")

sec(H, "plain", BP, first=101)
I("pick the pear up from the table", pick(O("pear"), on(O("table"))),
  scene=S(o("table_1", 0.5, 0.0, z=-0.01), o("pear_1", 0.45, 0.1, "yellow"), o("peach_1", 0.5, -0.15, "orange")),
  out=["pear_1"], note="from the table (a support) = on it")
I("put the eggplant on the tray", put(O("eggplant"), on(O("tray"))),
  scene=S(o("eggplant_1", 0.35, 0.2, "purple"), o("tray_1", 0.65, -0.1)),
  out=["eggplant_1", "tray_1"], note="20x7 cm eggplant on a 30x22 cm tray")
I("grasp the orange and place it in the basket", pick(O("orange")), place(HELD, in_(O("basket"))),
  scene=S(o("orange_1", 0.35, 0.2, "orange"), o("basket_1", 0.7, -0.05, receptacle=True)),
  out=["orange_1", "basket_1"], note="one orange, one basket")
I("transfer the cup to the saucer", put(O("cup"), on(O("saucer"))),
  scene=S(o("cup_1", 0.35, 0.2, "white"), o("saucer_1", 0.65, -0.1, "white", size=(0.15, 0.15, 0.02), receptacle=True)),
  out=["cup_1", "saucer_1"], note="transfer to = put; a saucer is a support (receptacle declared)")

sec(H, "plain", TC, first=101)
I("sponge -> sink", put(O("sponge"), in_(O("sink"))),
  scene=S(o("sponge_1", 0.35, 0.2, "yellow"), o("sink_1", 0.7, -0.1, size=(0.35, 0.3, 0.15), receptacle=True)),
  out=["sponge_1", "sink_1"], note="a sink is a container: into")
I("scissors.", pick(O("scissors")),
  scene=S(o("scissors_1", 0.5, 0.0, "black"), o("ruler_1", 0.5, 0.25, size=(0.3, 0.03, 0.005))),
  out=["scissors_1"], note="one-word command")

sec(H, "plain", NN, first=101)
I("The knife, please give.", pick(O("knife")),
  scene=S(o("knife_1", 0.5, 0.1), o("fork_1", 0.5, -0.15)),
  out=["knife_1"], note="verb last")
I("Please put the apple in basket.", put(O("apple"), in_(O("basket"))),
  scene=S(o("apple_1", 0.35, 0.2, "red"), o("basket_1", 0.7, -0.1, receptacle=True)),
  out=["apple_1", "basket_1"], note="article drop before the destination")
I("Bring for me the lemon.", pick(O("lemon")),
  scene=S(o("lemon_1", 0.5, 0.1, "yellow"), o("cup_1", 0.5, -0.2, "white")),
  out=["lemon_1"], note="Portuguese order 'traga para mim'; bring for me = pick (README)")

# ============================================================================ benchmark chains
sec(H, "pronoun", BP, first=101)
I("grasp the blue block, stack it on top of the red block, then take the pink block and drop it in the drawer",
  pick(O("block", c="blue")), place(HELD, on(O("block", c="red"))),
  pick(O("block", c="pink")), place(HELD, in_(O("drawer"))),
  scene=S(o("block_1", 0.35, 0.25, "blue"), o("block_2", 0.6, 0.2, "red"), o("block_3", 0.35, -0.05, "pink"),
          o("drawer_1", 0.7, -0.2, receptacle=True)),
  out=["block_1", "block_2", "block_3", "drawer_1"], note="CALVIN-style chain of two puts; 'it' = the block just picked")

sec(H, "verb-unsupported", BP, first=101)
I("pick up the yellow block from the tray, place it in the drawer and then turn on the light",
  pick(O("block", c="yellow"), on(O("tray"))), place(HELD, in_(O("drawer"))), top=("turn on the light",),
  scene=S(o("tray_1", 0.4, 0.15, size=(0.3, 0.22, 0.03)), o("block_1", 0.4, 0.15, "yellow", z=0.055),
          o("block_2", 0.4, -0.2, "yellow"), o("drawer_1", 0.72, -0.1, receptacle=True)),
  out=["block_1", "drawer_1"], note="the yellow block on the tray (the other is on the table); trailing unsupported step is a top-level span")

sec(H, "relation", BP, first=101)
I("move the apple to the left of the can", put(O("apple"), left(O("can"))),
  scene=S(o("apple_1", 0.35, 0.2, "red"), o("can_1", 0.65, -0.1, "red")),
  out=["apple_1", "defer"], note="directional destination with no cue: robot left and camera left are opposite sides of the can")
