"""heldout9, part E (author F15, ids 101-199 of each class): ``benchmark-paraphrase-8``, task
language in the style of manipulation benchmarks (LIBERO, CALVIN, RLBench, VIMA, Language-Table,
BEHAVIOR, RoboCasa, Open-X) and human paraphrases of it, reworded by hand (no benchmark file or
corpus sentence copied): pick / place with multi-word object names, table regions, parts,
plurals, coordination and unsupported verbs. Conventions: ``items_heldout9_d.py``'s docstring.
"""

from build import I, sec
from kit import *
from items_heldout9_d import b, line, table

H = "heldout9"
B = "benchmark-paraphrase-8"


def cabinet(drawers=("top", "middle", "bottom"), x=0.78, y=0.3) -> list:
    """A cabinet with the named drawers as parts (ids ``drawer_<name>``), top drawer highest."""
    zs = {"top": 0.33, "middle": 0.2, "bottom": 0.07}
    return [o("cabinet_1", x, y, "brown", material="wood")] + [
        o(f"drawer_{d}", x, y, z=zs[d], part_of="cabinet_1", part=f"{d} drawer") for d in drawers]


def stove(x=0.62, y=-0.25) -> list:
    """A stove with a front (nearer the robot) and a back burner as parts."""
    return [o("stove_1", x, y, "black"), o("burner_front", x - 0.09, y, z=0.055, part_of="stove_1", part="front burner"),
            o("burner_back", x + 0.09, y, z=0.055, part_of="stove_1", part="back burner")]


# ----------------------------------------------------------------------------- multiword
sec(H, "multiword", B, first=101)
I("lift the alphabet soup and set it down inside the basket",
  put(O("alphabet soup"), in_(O("basket"))),
  scene=S(b("alphabet-soup_1", 0.45, 0.25), b("tomato-soup_1", 0.45, 0.05), b("cream-cheese-box_1", 0.4, -0.15),
          b("basket_1", 0.7, -0.25)),
  out=["alphabet-soup_1", "basket_1"], note="the whole name: alphabet soup, not the tomato soup; one basket")
I("the salad dressing goes on the plate",
  put(O("salad dressing"), on(O("plate"))),
  scene=S(b("salad-dressing_1", 0.45, 0.2), b("bbq-sauce_1", 0.45, 0.0), b("plate_1", 0.65, -0.25)),
  out=["salad-dressing_1", "plate_1"], note="'X goes on Y' = put X on Y")
I("place the bbq sauce to the right of the ketchup",
  put(O("bbq sauce"), right(O("ketchup"))),
  scene=S(b("bbq-sauce_1", 0.4, 0.3), b("tomato-sauce_1", 0.4, 0.1), b("ketchup_1", 0.65, -0.1), cam=False),
  out=["bbq-sauce_1", "ketchup_1"], note="a put with a directional destination; the ketchup is the destination anchor")
I("move the chocolate pudding onto the serving tray",
  put(O("chocolate pudding"), on(O("serving tray"))),
  scene=S(b("chocolate-pudding_1", 0.4, 0.25), b("milk_1", 0.4, 0.0), b("serving-tray_1", 0.65, -0.2, size=(0.3, 0.22, 0.03),
          receptacle=True)),
  out=["chocolate-pudding_1", "serving-tray_1"], note="both names whole; one pudding, one serving tray")
I("pick the coke can",
  pick(O("coke can")),
  scene=S(b("coke-can_1", 0.5, 0.2, "red", size=(0.066, 0.066, 0.12)), b("sprite-can_1", 0.5, -0.1, "green",
          size=(0.066, 0.066, 0.12))),
  out=["coke-can_1"], note="Open-X style terse task; the whole name picks the coke can, not the sprite can")

# ----------------------------------------------------------------------------- region
sec(H, "region", B, first=101)
I("take the black bowl sitting at the table center, then set it on the plate",
  put(O("bowl", c="black"), on(O("plate")), on(T("center"))),
  scene=S(table(), b("bowl_1", 0.5, 0.0, "black"), b("bowl_2", 0.3, 0.42, "black"), b("plate_1", 0.5, -0.4)),
  out=["bowl_1", "plate_1"], note="two black bowls; bowl_1 is in the table's middle third, bowl_2 at the front-left edge")
I("move the red mug to the left side of the table",
  put(O("mug", c="red"), on(T("left"))),
  scene=S(table(), b("mug_1", 0.45, -0.3, "red"), b("mug_2", 0.45, -0.1, "white"), cam=False),
  out=["mug_1", "table_1"], note="a region destination (robot frame only); the red mug goes to the +y half")
I("slide the green sponge over to the back right corner of the table",
  put(O("sponge", c="green"), on(T("back_right"))),
  scene=S(table(), b("sponge_1", 0.35, 0.2, "green"), b("sponge_2", 0.35, -0.1, "yellow"), cam=False),
  out=["sponge_1", "table_1"], note="'slide X over to Y' = put; back right = far (+x), right (-y) quadrant")
I("pick up the cup from the front left of the table",
  pick(O("cup"), on(T("front_left"))),
  scene=S(table(), b("cup_1", 0.25, 0.35), b("cup_2", 0.75, -0.35), b("cup_3", 0.75, 0.35), cam=False),
  out=["cup_1"], note="three cups, one per quadrant; cup_1 is in the front-left quadrant (robot frame)")

# ----------------------------------------------------------------------------- part
sec(H, "part", B, first=101)
I("stow the white ramekin inside the cabinet's top drawer",
  put(O("ramekin", c="white"), in_(O("drawer", part="top drawer", of=O("cabinet")))),
  scene=S(*cabinet(), b("ramekin_1", 0.4, 0.1, "white"), b("ramekin_2", 0.4, -0.15, "blue")),
  out=["ramekin_1", "drawer_top"], note="'stow X in Y' = put; the cabinet declares a top drawer")
I("place the moka pot on the front burner of the stove",
  put(O("moka pot"), on(O("burner", part="front burner", of=O("stove")))),
  scene=S(*stove(), b("moka-pot_1", 0.4, 0.25), b("pot_1", 0.3, 0.0)),
  out=["moka-pot_1", "burner_front"], note="the stove declares a front and a back burner")
I("put the spoon in the back compartment of the caddy",
  put(O("spoon"), in_(O("compartment", part="back compartment", of=O("caddy")))),
  scene=S(o("caddy_1", 0.55, 0.2), o("compartment_front", 0.46, 0.2, z=0.05, part_of="caddy_1", part="front compartment",
          receptacle=True),
          o("compartment_back", 0.64, 0.2, z=0.05, part_of="caddy_1", part="back compartment", receptacle=True),
          b("spoon_1", 0.35, -0.15), b("fork_1", 0.35, -0.35)),
  out=["spoon_1", "compartment_back"], note="the caddy declares a front and a back compartment")
I("now put the bowl into the middle drawer",
  put(O("bowl"), in_(O("drawer", part="middle drawer"))),
  scene=S(*cabinet(), b("bowl_1", 0.4, -0.1), b("plate_1", 0.4, -0.35)),
  out=["bowl_1", "drawer_middle"], note="part named without its parent (no part_of); 'now' a filler")
I("put the cup in the cabinet's bottom drawer",
  put(O("cup"), in_(O("drawer", part="bottom drawer", of=O("cabinet")))),
  scene=S(*cabinet(drawers=("top", "middle")), b("cup_1", 0.4, -0.1), b("plate_1", 0.4, -0.35)),
  out=["cup_1", "defer"], note="the cabinet declares only a top and a middle drawer: the place aborts missing-anchor")

# ----------------------------------------------------------------------------- verb-unsupported
sec(H, "verb-unsupported", B, first=101)
I("open up the top drawer on the wooden cabinet halfway", err=True,
  note="opening is no supported action and nothing else is asked")
I("push the blue block to the left", err=True, note="Language-Table style push: not supported, nothing else asked")
I("put the frying pan on the stove and turn it on",
  put(O("frying pan"), on(O("stove"))), top=["turn it on"],
  scene=S(b("stove_1", 0.65, -0.2, "black"), b("frying-pan_1", 0.4, 0.2), b("pot_1", 0.3, -0.12)),
  out=["frying-pan_1", "stove_1"], note="the trailing unsupported step is a top-level span; the put does not depend on it")
I("wipe down the plate using the sponge", err=True, note="wiping is not supported; nothing else asked")

# ----------------------------------------------------------------------------- pronoun
sec(H, "pronoun", B, first=101)
I("place the object you are holding on the plate",
  place(HELD, on(O("plate"))),
  scene=S(b("mug_1", 0.3, 0.0, z=0.4), b("mug_2", 0.5, 0.3), b("plate_1", 0.55, -0.2), b("bowl_1", 0.55, 0.05),
          held="mug_1"),
  out=["plate_1"], note="the held object: only a place")
I("move over to the yellow cube, then lift it",
  pick(O("cube", c="yellow")),
  scene=S(b("cube_1", 0.5, 0.2, "yellow"), b("cube_2", 0.5, 0.0, "red"), b("cube_3", 0.5, -0.2, "blue")),
  out=["cube_1"], note="'go to X and pick it up' = pick X")
I("pick up the butter, then put it down next to the milk",
  put(O("butter"), nxt(O("milk"))),
  scene=S(b("butter_1", 0.4, 0.25), b("cream-cheese_1", 0.4, 0.05), b("milk_1", 0.65, -0.2)),
  out=["butter_1", "milk_1"], note="'it' = the butter just picked; next_to destination")

# ----------------------------------------------------------------------------- plural
sec(H, "plural", B, first=101)
I("put the two mugs onto the tray",
  put(O("mug", n=2), on(O("tray"))),
  scene=S(b("mug_1", 0.4, 0.25), b("mug_2", 0.4, 0.05), b("bowl_1", 0.4, -0.18), b("tray_1", 0.7, -0.2)),
  out=[["mug_1", "mug_2"], "tray_1", ["mug_1", "mug_2"], "tray_1"], note="exactly two mugs; one pair per member")
I("move every green block into the bin",
  put(O("block", c="green", n="all"), in_(O("bin"))),
  scene=S(*line("block", 5, x=0.35, y0=0.4, colors=["green", "blue", "green", "blue", "green"]),
          b("bin_1", 0.7, 0.0, size=(0.25, 0.25, 0.2))),
  out=[["block_1", "block_3", "block_5"], "bin_1"] * 3, note="three green blocks, each picked and dropped in the bin")
I("stack both red cubes on the blue plate",
  put(O("cube", c="red", n=2), on(O("plate", c="blue"))),
  scene=S(b("cube_1", 0.4, 0.3, "red"), b("cube_2", 0.4, 0.1, "red"), b("cube_3", 0.4, -0.1, "green"),
          b("plate_1", 0.7, -0.25, "blue"), b("plate_2", 0.7, 0.25, "white")),
  out=[["cube_1", "cube_2"], "plate_1", ["cube_1", "cube_2"], "plate_1"],
  note="'stack X on Y' = put on; exactly two red cubes; the blue plate")

# ----------------------------------------------------------------------------- coordination
sec(H, "coordination", B, first=101)
I("the ketchup and the tomato sauce both go into the basket",
  put(O("ketchup"), in_(O("basket"))), put(O("tomato sauce"), in_(O("basket"))),
  scene=S(b("ketchup_1", 0.4, 0.3), b("tomato-sauce_1", 0.4, 0.1), b("bbq-sauce_1", 0.4, -0.1),
          b("basket_1", 0.7, -0.2)),
  out=["ketchup_1", "basket_1", "tomato-sauce_1", "basket_1"],
  note="'X and Y go into Z' = two puts sharing one destination (repeated on each place)")
I("set the blue cup on the front plate and the pink cup on the back plate",
  put(O("cup", c="blue"), on(O("plate")), daf=["frontmost"]), put(O("cup", c="pink"), on(O("plate")), daf=["backmost"]),
  scene=S(b("cup_1", 0.35, 0.3, "blue"), b("cup_2", 0.35, 0.15, "pink"), b("plate_1", 0.35, -0.25),
          b("plate_2", 0.7, -0.25), cam=False),
  out=["cup_1", "plate_1", "cup_2", "plate_2"], note="robot frame only: plate_1 is the front plate, plate_2 the back one")
I("pick up the pear and the peach and put them in the bowl",
  put(O("pear"), in_(O("bowl"))), put(O("peach"), in_(O("bowl"))),
  scene=S(b("pear_1", 0.4, 0.25), b("peach_1", 0.4, 0.05), b("apple_1", 0.4, -0.15, "red"),
          b("bowl_1", 0.7, -0.2, size=(0.2, 0.2, 0.08))),
  out=["pear_1", "bowl_1", "peach_1", "bowl_1"], note="'them' = the two coordinated objects: two puts into the bowl")

# ----------------------------------------------------------------------------- ellipsis
sec(H, "ellipsis", B, first=101)
I("put the lemon in the bowl, and the pear as well",
  put(O("lemon"), in_(O("bowl"))), put(O("pear"), in_(DEST)),
  scene=S(b("lemon_1", 0.4, 0.25, "yellow"), b("pear_1", 0.4, 0.05), b("orange_1", 0.4, -0.15, "orange"),
          b("bowl_1", 0.7, -0.2, size=(0.2, 0.2, 0.08))),
  out=["lemon_1", "bowl_1", "pear_1", "bowl_1"], note="'as well' = the same destination")
I("set the bottle down on the tray and the can to the left of it",
  put(O("bottle"), on(O("tray"))), put(O("can"), left(DEST)),
  scene=S(b("bottle_1", 0.35, 0.3), b("can_1", 0.35, 0.1), b("tray_1", 0.7, -0.15), cam=False),
  out=["bottle_1", "tray_1", "can_1", "tray_1"], note="'to the left of it' right after a place = left_of the destination")

# ----------------------------------------------------------------------------- other
sec(H, "other", B, first=101)
I("put the leftmost apple in the basket and the other apple on the plate",
  put(O("apple"), in_(O("basket")), af=["leftmost"]), put(O("apple", other=True), on(O("plate"))),
  scene=S(b("apple_1", 0.35, 0.3, "red"), b("apple_2", 0.35, 0.05, "red"), b("basket_1", 0.7, 0.2),
          b("plate_1", 0.7, -0.25), cam=False),
  out=["apple_1", "basket_1", "apple_2", "plate_1"], note="two apples; 'the other apple' = not the first put's apple")

# ----------------------------------------------------------------------------- ordinal
sec(H, "ordinal", B, first=101)
I("pick up the second block from the right and put it on the plate",
  put(O("block"), on(O("plate")), af=[("rightmost", 2)]),
  scene=S(*line("block", 4, x=0.35, y0=0.35), b("plate_1", 0.7, 0.0), cam=False),
  out=["block_3", "plate_1"], note="four blocks; the second from the right (robot frame) is block_3")
I("the third bottle from the left goes into the crate",
  put(O("bottle"), in_(O("crate")), af=[("leftmost", 3)]),
  scene=S(*line("bottle", 4, x=0.35, y0=0.35), b("crate_1", 0.75, 0.0, size=(0.3, 0.25, 0.2), receptacle=True), cam=False),
  out=["bottle_3", "crate_1"], note="four bottles; the third from the left is bottle_3; the crate holds it")

# ----------------------------------------------------------------------------- superlative
sec(H, "superlative", B, first=101)
I("move the block closest to the robot into the bowl",
  put(O("block"), in_(O("bowl")), af=["frontmost"], cue="robot"),
  scene=S(b("block_1", 0.3, 0.2), b("block_2", 0.5, 0.2), b("block_3", 0.65, 0.2), b("bowl_1", 0.5, -0.25)),
  out=["block_1", "bowl_1"], note="'closest to the robot' = frontmost, robot cue (on both primitives)")

# ----------------------------------------------------------------------------- relation
sec(H, "relation", B, first=101)
I("put the apple that is next to the banana on the plate",
  put(O("apple"), on(O("plate")), nxt(O("banana"))),
  scene=S(b("banana_1", 0.45, 0.2), b("apple_1", 0.45, 0.05, "red"), b("apple_2", 0.45, -0.35, "red"), b("plate_1", 0.75, -0.1)),
  out=["apple_1", "plate_1"], note="apple_1 lies beside the banana, apple_2 far off")
I("stack the yellow block on top of the green block",
  put(O("block", c="yellow"), on(O("block", c="green"))),
  scene=S(b("block_1", 0.45, 0.2, "yellow"), b("block_2", 0.45, 0.0, "green", receptacle=True),
          b("block_3", 0.45, -0.2, "red")),
  out=["block_1", "block_2"], note="VIMA-style stacking: on the green block (marked as a support)")

# ----------------------------------------------------------------------------- verb
sec(H, "verb", B, first=101)
I("relocate the cracker box onto the tray",
  put(O("cracker box"), on(O("tray"))),
  scene=S(b("cracker-box_1", 0.4, 0.2), b("cookie-box_1", 0.4, -0.05), b("tray_1", 0.7, -0.2)),
  out=["cracker-box_1", "tray_1"], note="'relocate' = put")
I("transfer the peach into the basket",
  put(O("peach"), in_(O("basket"))),
  scene=S(b("peach_1", 0.4, 0.2), b("pear_1", 0.4, 0.0), b("basket_1", 0.7, -0.2)),
  out=["peach_1", "basket_1"], note="'transfer' = put")
I("carry the tomato over to the plate",
  put(O("tomato"), on(O("plate"))),
  scene=S(b("tomato_1", 0.4, 0.2, "red"), b("potato_1", 0.4, 0.0), b("plate_1", 0.7, -0.2)),
  out=["tomato_1", "plate_1"], note="'carry X over to Y' = put; a plate takes 'on'")

# ----------------------------------------------------------------------------- politeness
sec(H, "politeness", B, first=101)
I("Could you please put the soup can in the basket?",
  put(O("soup can"), in_(O("basket"))),
  scene=S(b("soup-can_1", 0.4, 0.2), b("soda-can_1", 0.4, 0.0), b("basket_1", 0.7, -0.2)),
  out=["soup-can_1", "basket_1"], note="a human paraphrase of a task; the request frame is consumed")

# ----------------------------------------------------------------------------- plain
sec(H, "plain", B, first=101)
I("place the potato into the cooking pot",
  put(O("potato"), in_(O("cooking pot"))),
  scene=S(b("potato_1", 0.4, 0.2), b("tomato_1", 0.4, 0.0, "red"), b("cooking-pot_1", 0.7, -0.2, size=(0.2, 0.2, 0.12))),
  out=["potato_1", "cooking-pot_1"], note="one potato; the cooking pot holds it")
I("put eggplant into sink please",
  put(O("eggplant"), in_(O("sink"))),
  scene=S(b("eggplant_1", 0.4, 0.2), b("zucchini_1", 0.4, 0.0), b("sink_1", 0.7, -0.2, size=(0.4, 0.35, 0.15))),
  out=["eggplant_1", "sink_1"], note="article drops as in Open-X task strings")
I("take the carrot out of the pot and put it on the plate",
  put(O("carrot"), on(O("plate")), in_(O("pot"))),
  scene=S(b("pot_1", 0.45, 0.2), b("carrot_1", 0.45, 0.2, z=0.035), b("carrot_2", 0.45, -0.05), b("plate_1", 0.7, -0.25)),
  out=["carrot_1", "plate_1"], note="source 'out of Y' with Y a container = in Y; carrot_1 lies in the pot")
I("Task: put the milk next to the butter",
  put(O("milk"), nxt(O("butter"))),
  scene=S(b("milk_1", 0.4, 0.25), b("orange-juice_1", 0.4, 0.05), b("butter_1", 0.7, -0.2)),
  out=["milk_1", "butter_1"], note="'Task:' is a benchmark label, formatting")

# ----------------------------------------------------------------------------- plain (more)
sec(H, "plain", B, first=101)
I("place the white mug on the saucer",
  put(O("mug", c="white"), on(O("saucer"))),
  scene=S(b("mug_1", 0.4, 0.2, "white"), b("mug_2", 0.4, 0.0, "black"), b("saucer_1", 0.7, -0.2, size=(0.15, 0.15, 0.02))),
  out=["mug_1", "saucer_1"], note="the white one of two mugs; a saucer is a plate-like support")
I("move the sponge into the sink basin",
  put(O("sponge"), in_(O("sink basin"))),
  scene=S(b("sponge_1", 0.4, 0.2, "yellow"), b("dish-brush_1", 0.4, 0.0), b("sink-basin_1", 0.7, -0.2,
          size=(0.4, 0.35, 0.15), receptacle=True)),
  out=["sponge_1", "sink-basin_1"], note="one sponge; the sink basin holds it")
I("grasp the spatula and lay it in the drawer",
  put(O("spatula"), in_(O("drawer"))),
  scene=S(b("spatula_1", 0.4, 0.2, size=(0.25, 0.06, 0.02)), b("ladle_1", 0.4, -0.05, size=(0.25, 0.07, 0.06)),
          b("drawer_1", 0.75, -0.1, size=(0.3, 0.4, 0.1))),
  out=["spatula_1", "drawer_1"], note="'lay X in Y' = put; the drawer's smaller side 0.3 m holds the 0.06 m spatula")
I("pick the orange juice up and drop it into the basket",
  put(O("orange juice"), in_(O("basket"))),
  scene=S(b("orange-juice_1", 0.4, 0.2), b("milk_1", 0.4, 0.0), b("basket_1", 0.7, -0.2)),
  out=["orange-juice_1", "basket_1"], note="'drop it into' after the pick = place in")

# ----------------------------------------------------------------------------- deferring scenes
sec(H, "plural", B, first=101)
I("put the two bowls into the sink",
  put(O("bowl", n=2), in_(O("sink"))),
  scene=S(b("bowl_1", 0.35, 0.3), b("bowl_2", 0.35, 0.1), b("bowl_3", 0.35, -0.1),
          b("sink_1", 0.72, -0.2, size=(0.4, 0.35, 0.15))),
  out=["defer"], note="'the two bowls' with three in the scene: the count does not match, clarify")
sec(H, "plain", B, first=101)
I("grab the ketchup and place it inside the basket",
  put(O("ketchup"), in_(O("basket"))),
  scene=S(b("ketchup_1", 0.35, 0.0), b("mustard_1", 0.35, -0.2, "yellow"), b("basket_1", 0.7, 0.3),
          b("basket_2", 0.7, -0.3)),
  out=["ketchup_1", "defer"], note="one ketchup, but two identical baskets: the place is ambiguous")
sec(H, "relation", B, first=101)
I("move the bowl so it ends up left of the plate",
  put(O("bowl"), left(O("plate"))),
  scene=S(b("bowl_1", 0.35, 0.3), b("cup_1", 0.35, 0.05), b("plate_1", 0.65, -0.1)),
  out=["bowl_1", "defer"],
  note="goal wording = put; no cue and the camera is in the scene: left of the plate differs between the frames")
