"""Heldout2 split (session 4, untouched), part E: benchmark-paraphrase-2, task language in the
style of benchmarks not paraphrased before (ALFRED, BEHAVIOR, RoboCasa, ManiSkill, Open-X /
Bridge, RT-1), reworded by hand, never copied; spread over the classes. Written from the
schema and the README conventions only."""
# flake8: noqa
from build import I, sec
from kit import *

H = "heldout2"
B = "benchmark-paraphrase-2"
SINK = dict(size=(0.35, 0.3, 0.15), receptacle=True, graspable=False)
COUNTER = dict(size=(0.4, 0.35, 0.05), receptacle=True, graspable=False)

# ------------------------------------------------ Bridge / Open-X style (table-top kitchen toys)
sec(H, "plain", B)
I("put the spoon in the pot", put(O("spoon"), in_(O("pot"))),
  scene=S(o("spoon_1", 0.4, 0.15), o("fork_1", 0.4, -0.05), o("pot_1", 0.65, 0.15), o("pan_1", 0.65, -0.2)),
  out=["spoon_1", "pot_1"], note="the pan is the pot's look-alike; the fork is the spoon's")
I("stick the eggplant into the yellow basket", put(O("eggplant"), in_(O("basket", "yellow"))),
  scene=S(o("eggplant_1", 0.4, 0.15), o("basket_1", 0.65, 0.2, "yellow"), o("basket_2", 0.65, -0.2, "blue")),
  out=["eggplant_1", "basket_1"], note="'stick X into Y' = put; the basket's colour decides")
I("move the toy knife to the right of the pot", put(O("toy knife"), right(O("pot"))),
  scene=S(o("toy-knife_1", 0.4, 0.2), o("knife_1", 0.4, -0.05), o("pot_1", 0.65, 0.0), cam=False),
  out=["toy-knife_1", "pot_1"], note="'toy knife' is its own category; robot frame only")
I("drop the cloth onto the left side of the table", put(O("cloth"), on(T("left"))))

sec(H, "relation", B)
I("move the corn into the pot that's in the sink", pick(O("corn")), place(HELD, in_(O("pot")), in_(O("sink"), 0)),
  scene=S(o("corn_1", 0.4, 0.25, size=(0.15, 0.04, 0.04)), o("sink_1", 0.62, -0.15, **SINK),
          o("pot_1", 0.62, -0.15, z=0.08), o("pot_2", 0.35, 0.1)), out=["corn_1", "pot_1"],
  note="the sink qualifies the pot (relates to anchor 0): pot_1 is the one in the sink")
I("take the sushi out of the pan and set it on the cloth", pick(O("sushi"), in_(O("pan"))), place(HELD, on(O("cloth"))),
  scene=S(o("pan_1", 0.45, 0.2, size=(0.25, 0.25, 0.05)), o("sushi_1", 0.45, 0.2, z=0.04, size=(0.06, 0.03, 0.03)),
          o("sushi_2", 0.45, -0.15, size=(0.06, 0.03, 0.03)), o("cloth_1", 0.68, -0.2, size=(0.2, 0.2, 0.01),
          receptacle=True)), out=["sushi_1", "cloth_1"], note="'out of' a container = in: the sushi in the pan")
I("put the yellow towel to the right of the pot", put(O("towel", "yellow"), right(O("pot"))),
  scene=S(o("towel_1", 0.4, 0.2, "yellow"), o("towel_2", 0.4, -0.05, "green"), o("pot_1", 0.65, 0.0)),
  out=["towel_1", "defer"], note="the towel is clear; right of the pot: robot and camera disagree")

sec(H, "verb-unsupported", B)
I("flip the pot upright", err=True, scene=S(o("pot_1", 0.5, 0.0)), out=["defer"], note="reorienting is not pick and place")
I("knock the green can over", err=True)
I("fold the cloth in half", err=True)

sec(H, "part", B)
I("move the pot onto the left burner", put(O("pot"), on(O("burner", part="left burner"))),
  scene=S(o("pot_1", 0.4, 0.0), o("stove_1", 0.65, 0.0, size=(0.3, 0.4, 0.04), graspable=False),
          o("burner_1", 0.65, 0.1, cat="burner", part="left burner", part_of="stove_1", z=0.045, graspable=False,
            receptacle=True),
          o("burner_2", 0.65, -0.1, cat="burner", part="right burner", part_of="stove_1", z=0.045, graspable=False,
            receptacle=True)), out=["pot_1", "burner_1"], note="the part's own name, not a frame")

# ------------------------------------------------ ALFRED style (household rooms)
sec(H, "unparsed", B)
I("put a rinsed apple in the refrigerator", pick(O("apple"), un=["rinsed"]), place(HELD, in_(O("refrigerator"))),
  scene=S(o("apple_1", 0.45, 0.15), o("apple_2", 0.45, -0.1), o("refrigerator_1", 0.7, 0.0, size=(0.3, 0.3, 0.5),
          receptacle=True, graspable=False)), out=["defer"], note="a state ('rinsed') has no slot")
I("place a chilled tomato on the counter", pick(O("tomato"), un=["chilled"]), place(HELD, on(O("counter"))))
I("put the heated mug in the coffee machine", pick(O("mug"), un=["heated"]), place(HELD, in_(O("coffee machine"))))

sec(H, "plural", B)
I("put two pencils in the drawer", pick(O("pencil", n=2)), place(HELD, in_(O("drawer"))),
  scene=S(o("pencil_1", 0.4, 0.2, size=(0.15, 0.01, 0.01)), o("pencil_2", 0.4, 0.05, size=(0.15, 0.01, 0.01)),
          o("eraser_1", 0.4, -0.1, size=(0.05, 0.02, 0.01)), o("drawer_1", 0.68, -0.2, receptacle=True, graspable=False)),
  out=[["pencil_1", "pencil_2"], "drawer_1", ["pencil_1", "pencil_2"], "drawer_1"], note="exactly two pencils")
I("put two pencils in the drawer", pick(O("pencil", n=2)), place(HELD, in_(O("drawer"))),
  scene=S(o("pencil_1", 0.4, 0.2, size=(0.15, 0.01, 0.01)), o("pencil_2", 0.4, 0.05, size=(0.15, 0.01, 0.01)),
          o("pencil_3", 0.4, -0.1, size=(0.15, 0.01, 0.01)), o("drawer_1", 0.68, -0.2, receptacle=True, graspable=False)),
  out=["defer"], note="'two pencils' with three in view: which two is not said")

sec(H, "verb", B)
I("pick up the knife and cut the bread", pick(O("knife")), top=["cut the bread"], cls="verb-unsupported",
  note="the cut is unsupported; the pick does not depend on it")
I("carry the remote control over to the armchair", put(O("remote control"), on(O("armchair"))),
  note="an armchair is a support: 'to' = on; 'over' is a particle")

sec(H, "plain", B)
I("take the mug off the counter and put it in the coffee machine", pick(O("mug"), on(O("counter"))),
  place(HELD, in_(O("coffee machine"))))
I("put the credit card on the desk", put(O("credit card"), on(O("desk"))),
  scene=S(o("credit-card_1", 0.4, 0.15, size=(0.085, 0.054, 0.005)), o("key_1", 0.4, -0.05),
          o("desk_1", 0.7, -0.1, size=(0.3, 0.5, 0.05), receptacle=True, graspable=False)),
  out=["credit-card_1", "desk_1"], note="free-text categories")

# ------------------------------------------------ BEHAVIOR style (household activities)
sec(H, "plural", B)
I("put all the bowls into the cabinet", pick(O("bowl", n="all")), place(HELD, in_(O("cabinet"))),
  scene=S(o("bowl_1", 0.4, 0.2), o("bowl_2", 0.4, 0.0), o("plate_1", 0.4, -0.2),
          o("cabinet_1", 0.7, -0.2, graspable=False, receptacle=True)),
  out=[["bowl_1", "bowl_2"], "cabinet_1", ["bowl_1", "bowl_2"], "cabinet_1"], note="bare 'all the bowls'; the plate stays")
I("put both apples in the paper bag", pick(O("apple", n=2)), place(HELD, in_(O("paper bag"))),
  scene=S(o("apple_1", 0.4, 0.2), o("apple_2", 0.4, 0.0), o("paper-bag_1", 0.68, -0.2, size=(0.25, 0.15, 0.3), receptacle=True)),
  out=[["apple_1", "apple_2"], "paper-bag_1", ["apple_1", "apple_2"], "paper-bag_1"], note="exactly two apples")

sec(H, "unparsed", B)
I("put the empty soda can in the recycling bin", pick(O("soda can"), un=["empty"]), place(HELD, in_(O("recycling bin"))),
  scene=S(o("soda-can_1", 0.4, 0.15), o("recycling-bin_1", 0.68, -0.2, receptacle=True)), out=["defer"],
  note="emptiness has no slot, even with one can")

sec(H, "verb-unsupported", B)
I("put away the groceries", err=True, note="no destination said: nothing representable")
I("clean the countertop", err=True)

sec(H, "coordination", B)
I("pack the sandwich and the apple into the lunch box", put(O("sandwich"), in_(O("lunch box"))),
  put(O("apple"), in_(O("lunch box"))),
  scene=S(o("sandwich_1", 0.4, 0.2), o("apple_1", 0.4, 0.0), o("banana_1", 0.4, -0.15),
          o("lunch-box_1", 0.68, -0.2, size=(0.2, 0.15, 0.08), receptacle=True)),
  out=["sandwich_1", "lunch-box_1", "apple_1", "lunch-box_1"], note="'pack X into Y' = put in; two pairs")

# ------------------------------------------------ RoboCasa style (kitchen fixtures)
sec(H, "relation", B)
I("pick the cucumber from the counter and place it in the sink", pick(O("cucumber"), on(O("counter"))),
  place(HELD, in_(O("sink"))),
  scene=S(o("counter_1", 0.45, 0.2, **COUNTER), o("cucumber_1", 0.45, 0.2, z=0.07, size=(0.18, 0.04, 0.04)),
          o("sink_1", 0.65, -0.2, **SINK), o("cucumber_2", 0.65, -0.2, z=0.05, size=(0.18, 0.04, 0.04))),
  out=["cucumber_1", "sink_1"], note="two cucumbers: the one on the counter (the other already lies in the sink)")
I("move the mug from the sink to the counter", pick(O("mug"), in_(O("sink"))), place(HELD, on(O("counter"))),
  scene=S(o("sink_1", 0.6, -0.2, **SINK), o("mug_1", 0.6, -0.2, z=0.07), o("mug_2", 0.3, -0.3),
          o("counter_1", 0.45, 0.2, **COUNTER)), out=["mug_1", "counter_1"],
  note="'from' a container = in: the mug in the sink")
I("grab the bowl from the cabinet and set it on the counter", pick(O("bowl"), in_(O("cabinet"))),
  place(HELD, on(O("counter"))))
I("take the banana off the plate and drop it in the bowl", pick(O("banana"), on(O("plate"))), place(HELD, in_(O("bowl"))),
  scene=S(o("plate_1", 0.45, 0.2), o("banana_1", 0.45, 0.2, z=0.04), o("banana_2", 0.4, -0.15), o("bowl_1", 0.68, -0.2)),
  out=["banana_1", "bowl_1"], note="the banana on the plate")

sec(H, "verb-unsupported", B)
I("open the microwave door", err=True)
I("turn on the sink faucet", err=True, scene=S(o("sink_1", 0.6, 0.0, **SINK)), out=["defer"], note="turning on is unsupported")

sec(H, "part", B)
I("place the pan on the front left burner of the stove",
  put(O("pan"), on(O("burner", part="front left burner", of=O("stove")))),
  scene=S(o("pan_1", 0.35, 0.25, size=(0.25, 0.25, 0.05)), o("stove_1", 0.6, -0.1, size=(0.4, 0.4, 0.05), graspable=False),
          o("burner_1", 0.5, 0.0, cat="burner", part="front left burner", part_of="stove_1", z=0.055, graspable=False,
            receptacle=True),
          o("burner_2", 0.7, 0.0, cat="burner", part="back left burner", part_of="stove_1", z=0.055, graspable=False,
            receptacle=True)), out=["pan_1", "burner_1"], note="a declared part")

sec(H, "ordinal", B)
I("move the second plate from the left to the counter", put(O("plate"), on(O("counter")), af=[("leftmost", 2)]),
  scene=S(*row("plate", 4, x=0.4, dy=-0.22, y0=0.33), o("counter_1", 0.7, 0.0, **COUNTER), cam=False),
  out=["plate_2", "counter_1"], note="robot frame only; a counter is a support")

sec(H, "multiword", B)
I("move the canned food from the counter to the cabinet", pick(O("canned food"), on(O("counter"))),
  place(HELD, in_(O("cabinet"))))

# ------------------------------------------------ ManiSkill style (cubes, YCB objects)
sec(H, "plain", B)
I("stack the red cube on top of the green cube", put(O("cube", "red"), on(O("cube", "green"))),
  scene=S(o("cube_1", 0.45, 0.15, "red"), o("cube_2", 0.55, -0.15, "green"), o("cube_3", 0.4, -0.3, "red")),
  out=["defer"], note="two red cubes: the source is ambiguous")
I("stack the red cube on top of the green cube", put(O("cube", "red"), on(O("cube", "green"))),
  scene=S(o("cube_1", 0.45, 0.15, "red"), o("cube_2", 0.55, -0.15, "green"), o("cube_3", 0.4, -0.3, "blue")),
  out=["cube_1", "cube_2"], note="one red, one green")
I("pick up the mustard bottle", pick(O("mustard bottle")),
  scene=S(o("mustard-bottle_1", 0.45, 0.15), o("bleach-bottle_1", 0.45, -0.15)), out=["mustard-bottle_1"],
  note="two bottles told apart by name")

sec(H, "verb-unsupported", B)
I("push the cube to the goal region", err=True, scene=S(o("cube_1", 0.5, 0.0)), out=["defer"], note="pushing is unsupported")
I("turn the faucet handle", err=True)

sec(H, "superlative", B)
I("pick up the cube nearest to the robot base", pick(O("cube"), af=["frontmost"], cue="robot"),
  scene=S(*col("cube", 3, dx=0.15)), out=["cube_1"], note="nearest the robot = frontmost in the robot frame")

# ------------------------------------------------ RT-1 style (office kitchen)
sec(H, "plain", B)
I("move the coke can near the apple", put(O("coke can"), near(O("apple"))),
  scene=S(o("can_1", 0.4, 0.2), o("sponge_1", 0.4, 0.0), o("apple_1", 0.65, -0.2)), out=["can_1", "apple_1"],
  note="'coke can' is a lexicon synonym of can")
I("pick the chip bag from the middle drawer", pick(O("chip bag"), in_(O("drawer", part="middle drawer"))),
  scene=S(o("cabinet_1", 0.62, -0.1, graspable=False),
          o("drawer_1", 0.62, -0.1, cat="drawer", part="top drawer", part_of="cabinet_1", z=0.33, graspable=False,
            receptacle=True),
          o("drawer_2", 0.62, -0.1, cat="drawer", part="middle drawer", part_of="cabinet_1", z=0.2, graspable=False,
            receptacle=True),
          o("chip-bag_1", 0.62, -0.1, z=0.2, size=(0.15, 0.1, 0.05)), o("chip-bag_2", 0.62, -0.1, z=0.33,
            size=(0.15, 0.1, 0.05))),
  out=["chip-bag_1"], note="two chip bags, one per drawer: the part decides")
I("place the water bottle upright", err=True, cls="verb-unsupported", note="a pose without a destination: nothing to place on")
I("move the blue chip bag near the sponge", put(O("chip bag", "blue"), near(O("sponge"))),
  scene=S(o("chip-bag_1", 0.4, 0.2, "blue", size=(0.15, 0.1, 0.05)), o("chip-bag_2", 0.4, -0.05, "green",
          size=(0.15, 0.1, 0.05)), o("sponge_1", 0.65, -0.2)), out=["chip-bag_1", "sponge_1"],
  note="the colour picks the bag; 'near' is the destination relation")
