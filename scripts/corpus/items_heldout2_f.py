"""Heldout2 split (session 4, untouched), part F: crowd-style referring descriptions of
duplicates (several objects of one category told apart by colour, position, relation), each
with a scene where a wrong reading picks a wrong object. Written from the schema and the
README conventions only."""
# flake8: noqa
from build import I, sec
from kit import *

H = "heldout2"

sec(H, "attribute", "crowd")
mugs3 = [o("mug_1", 0.45, 0.25, "white"), o("mug_2", 0.45, 0.0, "black"), o("mug_3", 0.45, -0.25, "white")]
I("the black mug of the three", pick(O("mug", "black")), scene=S(*mugs3), out=["mug_2"],
  note="'of the three' adds no count; one black mug between two white ones")
I("grab the brown bottle, not the green ones", pick(O("bottle", "brown", ex=[X("green")])),
  scene=S(o("bottle_1", 0.45, 0.25, "green"), o("bottle_2", 0.45, 0.0, "brown"), o("bottle_3", 0.45, -0.25, "green")),
  out=["bottle_2"], note="colour plus an exclusion that agrees with it")

sec(H, "relation", "crowd")
plates2 = [o("plate_1", 0.5, 0.22, "white"), o("plate_2", 0.5, -0.22, "blue")]
I("the apple sitting on the blue plate", pick(O("apple"), on(O("plate", "blue"))),
  scene=S(*plates2, o("apple_1", 0.5, 0.22, z=0.06), o("apple_2", 0.5, -0.22, z=0.06)), out=["apple_2"],
  note="one apple on each plate: the anchor's colour decides")
I("pick up the fork lying next to the white plate", pick(O("fork"), nxt(O("plate", "white"))),
  scene=S(*plates2, o("fork_1", 0.5, 0.07), o("fork_2", 0.5, -0.38)), out=["fork_1"],
  note="fork_1 beside the white plate, fork_2 beside the blue one")
I("the mug closest to the blue plate", pick(O("mug"), closest(O("plate", "blue"))),
  scene=S(*plates2, o("mug_1", 0.35, 0.22), o("mug_2", 0.65, -0.05), o("mug_3", 0.3, -0.4)), out=["mug_2"],
  note="distances to the blue plate: mug_1 .48, mug_2 .23, mug_3 .27")
I("the mug farthest from the white plate", pick(O("mug"), farthest(O("plate", "white"))),
  scene=S(*plates2, o("mug_1", 0.35, 0.22), o("mug_2", 0.65, -0.05), o("mug_3", 0.3, -0.4)), out=["mug_3"],
  note="distances to the white plate: mug_1 .15, mug_2 .31, mug_3 .7")
I("the bowl with the banana in it", pick(O("bowl"), un=["banana in it"]),
  note="a contained object is not an anchor of the bowl the program can carry ('with ... in it'): reported")
I("the can in front of the red box", pick(O("can"), front(O("box", "red"))),
  scene=S(o("box_1", 0.55, 0.2, "red"), o("box_2", 0.55, -0.2, "yellow"), o("can_1", 0.4, 0.2), o("can_2", 0.4, -0.2),
          cam=False), out=["can_1"], note="robot frame only: in front = nearer the robot; can_2 is in front of the yellow box")
I("grab the lemon that is to the right of the lime", pick(O("lemon"), right(O("lime"))),
  scene=S(o("lime_1", 0.5, 0.0), o("lemon_1", 0.5, -0.15), o("lemon_2", 0.5, 0.15)), out=["defer"],
  note="robot right = lemon_1, camera right = lemon_2")
I("grab the lemon that is to the right of the lime", pick(O("lemon"), right(O("lime"))),
  scene=S(o("lime_1", 0.5, 0.0), o("lemon_1", 0.5, -0.15), o("lemon_2", 0.5, 0.15), cam=False), out=["lemon_1"],
  note="robot frame only: right = -y")

sec(H, "ordinal", "crowd")
I("of the four glasses in a row, the third from the left", pick(O("glass"), af=[("leftmost", 3)], un=["row"]),
  note="'of the four' adds no count; 'in a row' has no slot")
I("the second bowl from the right, the big one", pick(O("bowl", s="large"), af=[("rightmost", 2)]),
  scene=S(o("bowl_1", 0.5, 0.3, size_attr="large"), o("bowl_2", 0.5, 0.1, size_attr="large"),
          o("bowl_3", 0.5, -0.1, size_attr="small"), o("bowl_4", 0.5, -0.3, size_attr="large"), cam=False),
  out=["bowl_2"], note="large bowls from the robot's right: 4, 2, 1")

sec(H, "superlative", "crowd")
I("the yellow block farthest to the left", pick(O("block", "yellow"), af=["leftmost"]),
  scene=S(*row("block", 4, colors=["red", "yellow", "yellow", "yellow"]), cam=False), out=["block_2"],
  note="'farthest to the left' = leftmost; the red block is further left but not yellow")
I("the largest of the red apples", pick(O("apple", "red"), af=["largest"]),
  scene=S(o("apple_1", 0.45, 0.25, "red", size=(0.07, 0.07, 0.07)), o("apple_2", 0.45, 0.05, "red", size=(0.09, 0.09, 0.09)),
          o("apple_3", 0.45, -0.2, "green", size=(0.11, 0.11, 0.11))), out=["apple_2"],
  note="the green apple is bigger but not red")

sec(H, "negation", "crowd")
I("the spoon that isn't in the cup", pick(O("spoon"), in_(O("cup"), neg=True)),
  scene=S(o("cup_1", 0.5, 0.2), o("spoon_1", 0.5, 0.2, z=0.08, size=(0.03, 0.03, 0.15)), o("spoon_2", 0.45, -0.2)),
  out=["spoon_2"], note="spoon_1 stands in the cup")

sec(H, "middle", "crowd")
I("the middle of the three red cups", pick(O("cup", "red"), af=["middle"]),
  scene=S(*row("cup", 5, dy=-0.15, colors=["red", "red", "blue", "blue", "red"])), out=["cup_2"],
  note="red cups at y .3, .15, -.3: the middle red one is cup_2 (the middle cup is blue); 'of the three' adds no count")

sec(H, "coordination", "crowd")
I("move the white mug onto the blue plate and the black mug onto the white plate",
  put(O("mug", "white"), on(O("plate", "blue"))), put(O("mug", "black"), on(O("plate", "white"))),
  scene=S(*plates2, o("mug_1", 0.35, 0.1, "white"), o("mug_2", 0.35, -0.1, "black")),
  out=["mug_1", "plate_2", "mug_2", "plate_1"], note="two pairs crossing over: colours decide every role")

sec(H, "plain", "crowd")
I("just the blue one, please", pick(O("object", "blue")),
  scene=S(o("cup_1", 0.45, 0.2, "red"), o("block_1", 0.45, 0.0, "blue"), o("ball_1", 0.45, -0.2, "yellow")),
  out=["block_1"], note="no noun: category object; one blue object")
I("just the blue one, please", pick(O("object", "blue")),
  scene=S(o("cup_1", 0.45, 0.2, "blue"), o("block_1", 0.45, 0.0, "blue"), o("ball_1", 0.45, -0.2, "yellow")),
  out=["defer"], note="two blue objects")

sec(H, "comparative", "crowd")
I("the taller of the two green bottles", pick(O("bottle", "green"), af=["tallest"]),
  scene=S(o("bottle_1", 0.45, 0.25, "green", size=(0.07, 0.07, 0.2)), o("bottle_2", 0.45, 0.0, "green",
          size=(0.07, 0.07, 0.26)), o("bottle_3", 0.45, -0.25, "brown", size=(0.07, 0.07, 0.32))), out=["bottle_2"],
  note="the brown bottle is tallest but not green; 'of the two' adds no count")

sec(H, "relation", "crowd")
I("pick the red block that is left of the blue block", pick(O("block", "red"), left(O("block", "blue"))),
  scene=S(o("block_1", 0.5, 0.0, "blue"), o("block_2", 0.5, 0.15, "red"), o("block_3", 0.5, -0.15, "red"), cam=False),
  out=["block_2"], note="robot frame only: left = +y")
I("the cup behind the red cup", pick(O("cup"), behind(O("cup", "red"))),
  scene=S(o("cup_1", 0.35, 0.1, "red"), o("cup_2", 0.5, 0.1, "white"), o("cup_3", 0.35, -0.15, "white"), cam=False),
  out=["cup_2"], note="robot frame only: behind = farther from the robot; the anchor cannot be the target")
I("the apple on the left plate", pick(O("apple"), on(O("plate")), un=["left"]),
  scene=S(o("plate_1", 0.5, 0.22), o("plate_2", 0.5, -0.22), o("apple_1", 0.5, 0.22, z=0.06),
          o("apple_2", 0.5, -0.22, z=0.06), cam=False), out=["defer"],
  note="an anchor cannot carry an anchor-free constraint: 'left' is reported, so no execution")
I("the small cup next to the large cup", pick(O("cup", s="small"), nxt(O("cup", s="large"))),
  scene=S(o("cup_1", 0.5, 0.2, size_attr="large", size=(0.1, 0.1, 0.14)), o("cup_2", 0.5, 0.08, size_attr="small"),
          o("cup_3", 0.45, -0.25, size_attr="small")), out=["cup_2"], note="cup_2 stands beside the large cup")
