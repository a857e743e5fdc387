"""heldout8, part D (author F13, ids 101-199 of each class): the session's second fresh split,
written after heldout7 was scored. Parts D-F together cover every class of
data/corpus/README.md plus ``correction``, about a fifth of them plain requests.

Voices new to the corpus, one or two per file: part D ``crowd-5`` (crowd-written referring
descriptions of one object among look-alikes, RefCOCO style: bare phrases, lower case, run-ons,
chat spellings, the odd mistake); part E ``benchmark-paraphrase-7`` (task language in the style
of LIBERO, CALVIN, RLBench, VIMA, Language-Table, BEHAVIOR, RoboCasa and Open-X, reworded by
hand, and human paraphrases of it); part F ``non-native-4`` (a learner's English: adjectives
after the noun, "more big", plural and article slips, "over" / "at" for on) and
``hesitant-novice`` (a first-time user unsure how to talk to a robot: questions, hedges,
restarts, remarks about the robot itself).

Written by hand from the program schema (``language/query.py``), data/corpus/README.md's
conventions, docs/grounding.md, docs/scene.md and the call format of kit.py / build.py only: no
parser, grounder or bench was run on these items; no parser source, parser test, corpus jsonl
or other items file's sentences were read. Scene frames as in kit.py: robot left = +y, front =
nearer the robot (small x); the standard external camera stands across the table (its left =
-y, its front = large x). With no cue a directional word is read in every frame the scene
offers, so a scene meant to execute one has no camera (``cam=False``); a scene with the camera
whose frames disagree defers. Every object that receives a place is a receptacle and fits by
docs/grounding.md's rule. A scene with a table region holds ``table_1`` (top at z = 0).

Conventions applied in parts D-F beyond data/corpus/README.md (each consistent with it):

- A crowd description with no verb is a pick (README: a bare referring phrase). "its the X" /
  "it's the X" at the start of a description is framing, consumed like "that's"; a trailing
  "one" restating the noun ("the second one of the bottles") is the phrase itself.
- "the X that's <colour>" / "the X, <colour> one" = colour on the X; "the X thats not <colour>"
  = exclude that colour (README: "not the red one").
- "my left, not the robot's" corrects the frame in passing: cue ``user`` only, no conflict; a
  side said with two viewers that are not a correction ("on my left, from the robot's view")
  is a frame conflict.
- Benchmark placeholders and episode labels ("Task:", "[libero_10]", "(episode 4)") are
  formatting, consumed (README: step labels). "the grasped object" = the held object. A
  benchmark's "pick up X and place it in/on Y" is the put; "lift X" alone is a pick;
  "slide / move X onto Y" = put on (README: move X to Y). "push", "rotate", "open", "close",
  "turn on", "fold", "wipe" are unsupported: an error when nothing else is asked, a top-level
  span after a supported put that does not depend on them.
- Learner forms: an adjective after its noun ("the cup red", "bottle big") is that attribute;
  "more big of the two" = the bigger of the two (``largest``); "most near to you" = nearest
  you; "over the plate" / "at the tray" as a destination = on it; "inside of" = in; a noun
  left singular after a number ("two cup") is that plural; "take to me" = hand me (a pick).
- A novice's remarks about the robot or the talk itself ("is this how it works?", "I've
  never done this", "sorry if this is confusing", "can you hear me?", "did that make
  sense?") name no object and are fillers, consumed like the README's hedges; "uh" / "um" /
  "er" anywhere and a restarted phrase cut off by a dash ("the, the cup", "grab the- pick up
  the cup") keep only the completed phrase (the cut-off words are retracted like a
  self-correction).
"""

from build import I, sec
from kit import *

H = "heldout8"
#: Sizes of this part's categories not in kit.SIZES (w, d, h in metres).
SZ = {
    "laptop": (0.33, 0.23, 0.02), "phone": (0.15, 0.07, 0.01), "pen": (0.14, 0.015, 0.015),
    "pitcher": (0.1, 0.1, 0.2), "vase": (0.1, 0.1, 0.2), "teddy bear": (0.15, 0.12, 0.2),
    "stapler": (0.15, 0.04, 0.05), "remote control": (0.17, 0.05, 0.02), "peanut butter jar": (0.08, 0.08, 0.1),
    "jam jar": (0.07, 0.07, 0.09), "cream cheese box": (0.1, 0.05, 0.05), "butter": (0.1, 0.05, 0.04),
    "tape dispenser": (0.12, 0.05, 0.07), "keyboard": (0.12, 0.44, 0.03), "computer mouse": (0.1, 0.06, 0.04),
}


def b(oid: str, x: float, y: float, c: str | None = None, **kw) -> dict:
    """A scene object sized from SZ when its category is listed there."""
    cat = kw.get("cat") or oid.rsplit("_", 1)[0].replace("-", " ")
    if "size" not in kw and cat in SZ:
        kw["size"] = SZ[cat]
    return o(oid, x, y, c, **kw)


def table() -> dict:
    """The work surface (top at z = 0) for scenes with a table region."""
    return o("table_1", 0.5, 0.0, z=-0.01)


def up(oid: str, base: dict, c: str | None = None, dx: float = 0.0, dy: float = 0.0, **kw) -> dict:
    """An object standing on ``base`` (its bottom on the base's top), offset by dx, dy."""
    bx, by, bz = base["position"]
    top = bz + base["size"][2] / 2
    d = b(oid, bx + dx, by + dy, c, **kw)
    d["position"][2] = round(top + d["size"][2] / 2, 4)
    return d


def inside(oid: str, box: dict, c: str | None = None, **kw) -> dict:
    """An object standing in ``box`` (centre over its footprint, bottom 1 cm above its floor)."""
    bx, by, bz = box["position"]
    floor = bz - box["size"][2] / 2
    d = b(oid, bx, by, c, **kw)
    d["position"][2] = round(floor + 0.01 + d["size"][2] / 2, 4)
    return d


# ============================================================================ crowd-5
sec(H, "ordinal", "crowd-5", first=101)
I("2nd bottle from the right",
  pick(O("bottle"), af=[("rightmost", 2)]),
  scene=S(*row("bottle", 4), cam=False), out=["bottle_3"],
  note="four bottles in a row, robot frame only (no camera): from the right (-y) bottle_4, then bottle_3")
I("third cup counting from the left side",
  pick(O("cup"), af=[("leftmost", 3)]),
  scene=S(*row("cup", 4), cam=False), out=["cup_3"],
  note="'counting from the left side' names no viewer: robot frame only; from +y: cup_1, cup_2, cup_3")
I("the second green apple from the right in the photo",
  pick(O("apple", "green"), af=[("rightmost", 2)], cue="camera"),
  scene=S(*row("apple", 4, colors=["green", "red", "green", "green"])), out=["apple_3"],
  note="'in the photo' with a side = camera cue; the camera's right is +y: green apples from +y are "
       "apple_1, apple_3, apple_4, so the second is apple_3 (the red apple_2 is not counted)")
I("first book on the left, the red one",
  pick(O("book", "red"), af=["leftmost"]),
  scene=S(*row("book", 3, colors=["red", "blue", "red"]), cam=False), out=["book_1"],
  note="'first X on the left' = leftmost; the leftmost book is also the leftmost red one (book_1), "
       "so both readings of the apposition agree; robot frame only")
I("last plate on the right hand side",
  pick(O("plate"), af=["rightmost"]),
  scene=S(*row("plate", 3, y0=0.25, dy=-0.25), cam=False), out=["plate_3"],
  note="'the last X on the right' = rightmost (README); 'hand side' restates the side; robot frame: plate_3 at -y")

sec(H, "superlative", "crowd-5", first=101)
I("tallest one of the bottles",
  pick(O("bottle"), af=["tallest"]),
  scene=S(o("bottle_1", 0.5, 0.25, size=(0.07, 0.07, 0.15)), o("bottle_2", 0.5, 0.0, size=(0.07, 0.07, 0.3)),
          o("bottle_3", 0.5, -0.25, size=(0.07, 0.07, 0.22))), out=["bottle_2"],
  note="'one of the Xs' = one X; tallest is frame-free, so the camera does not matter: bottle_2 is 30 cm")
I("the mug thats closest to the laptop",
  pick(O("mug"), closest(O("laptop"))),
  scene=S(b("laptop_1", 0.5, 0.0), b("mug_1", 0.5, 0.28), b("mug_2", 0.5, -0.42)), out=["mug_1"],
  note="closest_to is frame-free: mug_1 is 28 cm from the laptop's centre, mug_2 42 cm")
I("red block furthest from the blue bowl",
  pick(O("block", "red"), farthest(O("bowl", "blue"))),
  scene=S(o("bowl_1", 0.5, 0.3, "blue"), o("bowl_2", 0.5, -0.3, "green"), o("block_1", 0.4, 0.15, "red"),
          o("block_2", 0.4, -0.12, "red"), o("block_3", 0.72, -0.36, "red"), o("block_4", 0.28, -0.45, "yellow")),
  out=["block_3"],
  note="'furthest' = farthest; from the blue bowl block_3 is the farthest red block (68 cm); from the green "
       "bowl it would be block_1, and the yellow block_4 is farther still but not red")
I("the biggest red apple",
  pick(O("apple", "red"), af=["largest"]),
  scene=S(o("apple_1", 0.5, 0.25, "red", size=(0.07, 0.07, 0.07)), o("apple_2", 0.5, 0.0, "red", size=(0.1, 0.1, 0.1)),
          o("apple_3", 0.5, -0.25, "green", size=(0.11, 0.11, 0.11))), out=["apple_2"],
  note="largest among the red apples: apple_2; the green apple_3 is bigger but not red")

sec(H, "middle", "crowd-5", first=101)
I("the middle glass out of the three",
  pick(O("glass"), af=["middle"]),
  scene=S(*row("glass", 3)), out=["glass_2"],
  note="'out of the three' restates the number (no count); three glasses in a row along y: the middle one "
       "is glass_2 in every frame, so the camera does not split it")
I("its the banana in the middle of the 3",
  pick(O("banana"), af=["middle"]),
  scene=S(*row("banana", 3, colors=["yellow", "yellow", "green"])), out=["banana_2"],
  note="'its the' is framing; 'of the 3' restates the number; banana_2 is the middle of the row in every frame")
I("center one of the blue cups",
  pick(O("cup", "blue"), af=["center"]),
  scene=S(o("cup_1", 0.5, 0.25, "blue"), o("cup_2", 0.5, 0.0, "blue"), o("cup_3", 0.5, -0.25, "blue"),
          o("cup_4", 0.72, 0.0, "red")), out=["cup_2"],
  note="'the center X' = anchor-free center among the phrase's candidates (the blue cups, in a row along y): "
       "cup_2; the red cup stands behind it and is no candidate")

sec(H, "negation", "crowd-5", first=101)
I("the cup thats not red",
  pick(O("cup", ex=[X("red")])),
  scene=S(*row("cup", 2, colors=["red", "blue"])), out=["cup_2"],
  note="'thats not red' excludes the red cup; one cup is left")
I("bowl which is not on the tray",
  pick(O("bowl"), on(O("tray"), neg=True)),
  scene=S(o("tray_1", 0.5, 0.22), up("bowl_1", o("tray_1", 0.5, 0.22), "white"), o("bowl_2", 0.5, -0.25, "white")),
  out=["bowl_2"],
  note="a negated on-anchor: bowl_1 stands on the tray, bowl_2 on the table")
I("pen, not the one in the cup",
  pick(O("pen"), in_(O("cup"), neg=True)),
  scene=S(o("cup_1", 0.5, 0.2, "white"), inside("pen_1", o("cup_1", 0.5, 0.2), size=(0.015, 0.015, 0.14)),
          b("pen_2", 0.45, -0.2)),
  out=["pen_2"],
  note="'not the one in the cup' = the pen that is not in the cup: pen_1 stands in the cup, pen_2 lies on the table")
I("apple but not the green one",
  pick(O("apple", ex=[X("green")])),
  scene=S(*row("apple", 2, colors=["green", "red"]), o("pear_1", 0.3, 0.0, "green")), out=["apple_2"],
  note="the green apple is excluded; the green pear is no apple")

sec(H, "exclusion", "crowd-5", first=101)
I("any of the mugs except the black one",
  pick(O("mug", ex=[X("black")])),
  scene=S(*row("mug", 3, colors=["black", "black", "white"])), out=["mug_3"],
  note="'any of the Xs' = one X; both black mugs are excluded, one white mug is left")
I("the fruit thats not a banana",
  pick(O("fruit", ex=[O("banana")])),
  scene=S(o("banana_1", 0.5, 0.25, "yellow"), o("pear_1", 0.5, 0.0, "green"), o("mug_1", 0.5, -0.25, "white")),
  out=["pear_1"],
  note="a class noun: 'fruit' names the banana and the pear (lexicon members); the banana is excluded, the mug "
       "is no fruit. check_labels matches categories exactly and cannot follow the class noun (it says defer)")

sec(H, "relation", "crowd-5", first=101)
I("the mug on the left of the laptop",
  pick(O("mug"), left(O("laptop"))),
  scene=S(b("laptop_1", 0.5, 0.0), o("mug_1", 0.5, 0.3), o("mug_2", 0.5, -0.3), cam=False), out=["mug_1"],
  note="'on the left of' = left_of; robot frame only (no camera): mug_1 is at +y of the laptop")
I("spoon next to the bowl thats on the tray",
  pick(O("spoon"), nxt(O("bowl")), on(O("tray"), 0)),
  scene=S(o("tray_1", 0.5, 0.25), up("bowl_1", o("tray_1", 0.5, 0.25)),
          up("spoon_1", o("tray_1", 0.5, 0.25), dy=-0.095), o("bowl_2", 0.5, -0.25),
          o("spoon_2", 0.5, -0.345)),
  out=["spoon_1"],
  note="the tray's bowl is bowl_1 (bowl_2 stands on the table); spoon_1 lies 1.5 cm from bowl_1, spoon_2 "
       "1.5 cm from bowl_2")
I("book under the phone",
  pick(O("book"), under(O("phone"))),
  scene=S(o("book_1", 0.5, 0.2, "blue"), up("phone_1", o("book_1", 0.5, 0.2)), o("book_2", 0.5, -0.2, "blue")),
  out=["book_1"],
  note="the phone lies on book_1; book_2 has nothing on it")
I("cup in between the plate and bowl",
  pick(O("cup"), *between(O("plate"), O("bowl"))),
  scene=S(o("plate_1", 0.5, 0.3), o("bowl_1", 0.5, -0.3), o("cup_1", 0.5, 0.0), o("cup_2", 0.75, 0.38)),
  out=["cup_1"],
  note="cup_1 stands midway between the plate and the bowl; cup_2 is behind the plate, not between")
I("glass behind the pitcher",
  pick(O("glass"), behind(O("pitcher"))),
  scene=S(b("pitcher_1", 0.45, 0.0), o("glass_1", 0.65, 0.0), o("glass_2", 0.45, -0.25), cam=False),
  out=["glass_1"],
  note="behind = farther from the robot in the robot frame (no camera): glass_1 is 20 cm behind the pitcher, "
       "glass_2 beside it")

sec(H, "attribute", "crowd-5", first=101)
I("spoon made of metal",
  pick(O("spoon", m="metal")),
  scene=S(o("spoon_1", 0.5, 0.2, material="wood"), o("spoon_2", 0.5, -0.2, material="metal")), out=["spoon_2"],
  note="'made of' + material (README): metal; the other spoon is wooden")
I("small green bowl",
  pick(O("bowl", "green", "small")),
  scene=S(o("bowl_1", 0.5, 0.25, "green", size=(0.1, 0.1, 0.05), size_attr="small"),
          o("bowl_2", 0.5, 0.0, "green", size=(0.16, 0.16, 0.07), size_attr="large"),
          o("bowl_3", 0.5, -0.25, "blue", size=(0.1, 0.1, 0.05), size_attr="small")),
  out=["bowl_1"],
  note="both colour and size count: bowl_1 is the only small green bowl")
I("the mug thats grey",
  pick(O("mug", "gray")),
  scene=S(*row("mug", 2, colors=["white", "gray"])), out=["mug_2"],
  note="colour in a relative clause; 'grey' takes the lexicon's canonical gray")
I("navy blue cup",
  pick(O("cup", "blue")),
  scene=S(*row("cup", 2, colors=["red", "blue"])), out=["cup_2"],
  note="'navy blue' is a lexicon synonym of blue (README: attribute values take the canonical word)")

sec(H, "comparative", "crowd-5", first=101)
I("the bigger of the 2 teddy bears",
  pick(O("teddy bear"), af=["largest"]),
  scene=S(o("teddy-bear_1", 0.5, 0.2, "brown", cat="teddy bear", size=(0.15, 0.12, 0.2)),
          o("teddy-bear_2", 0.5, -0.2, "brown", cat="teddy bear", size=(0.1, 0.08, 0.13))),
  out=["teddy-bear_1"],
  note="'the bigger of the two X' = largest (README); 'of the 2' restates the number")
I("bottle thats taller than the vase",
  pick(O("bottle"), A("taller_than", O("vase"))),
  scene=S(o("bottle_1", 0.5, 0.25, size=(0.07, 0.07, 0.3)), o("bottle_2", 0.5, 0.0, size=(0.07, 0.07, 0.12)),
          b("vase_1", 0.5, -0.25)),
  out=["bottle_1"],
  note="the vase is 20 cm tall; bottle_1 (30 cm) is taller, bottle_2 (12 cm) is not")

sec(H, "multiword", "crowd-5", first=101)
I("the cream cheese box next to the butter",
  pick(O("cream cheese box"), nxt(O("butter"))),
  scene=S(b("cream-cheese-box_1", 0.5, 0.2, cat="cream cheese box"), b("butter_1", 0.5, 0.13),
          b("cream-cheese-box_2", 0.5, -0.25, cat="cream cheese box")),
  out=["cream-cheese-box_1"],
  note="the name is the phrase as said; cream-cheese-box_1 lies 2 cm from the butter (edges), the other 33 cm")
I("small jar of peanut butter",
  pick(O("peanut butter jar", s="small")),
  scene=S(b("peanut-butter-jar_1", 0.5, 0.25, cat="peanut butter jar", size_attr="small"),
          b("peanut-butter-jar_2", 0.5, 0.0, cat="peanut butter jar", size=(0.1, 0.1, 0.14), size_attr="large"),
          b("jam-jar_1", 0.5, -0.25, cat="jam jar", size_attr="small")),
  out=["peanut-butter-jar_1"],
  note="'a jar of X' = 'X jar' (README: a vessel named by its contents); the small jam jar is another kind")
I("the can of soup",
  pick(O("soup can")),
  scene=S(o("soup-can_1", 0.5, 0.2, cat="soup can"), o("soda-can_1", 0.5, -0.2, "red", cat="soda can")),
  out=["soup-can_1"],
  note="'a can of soup' = 'soup can'; the soda can has another modifier, so it does not fit")

sec(H, "typo", "crowd-5", first=101)
I("the yelow cup on the rigth",
  pick(O("cup", "yellow"), af=["rightmost"]),
  scene=S(*row("cup", 3, colors=["yellow", "yellow", "red"]), cam=False), out=["cup_2"],
  note="typos corrected (yellow, right); the rightmost yellow cup in the robot frame is cup_2 (cup_3 is red)")
I("scisors next to the stapeler",
  pick(O("scissors"), nxt(O("stapler"))),
  scene=S(b("stapler_1", 0.5, 0.1, "black"), o("scissors_1", 0.5, 0.025), o("scissors_2", 0.5, -0.3)),
  out=["scissors_1"],
  note="typos corrected (scissors, stapler); scissors_1 lies 2 cm from the stapler, scissors_2 35 cm")

sec(H, "unparsed", "crowd-5", first=101)
I("smallest bowl, the empty one",
  pick(O("bowl"), af=["smallest"], un=("empty",)),
  scene=S(o("bowl_1", 0.5, 0.2, size=(0.1, 0.1, 0.05)), o("bowl_2", 0.5, -0.2)), out=["defer"],
  note="'empty' has no attribute key (README: half-empty is reported): reported, so the pick never executes")
I("mug with the cartoon dog on it",
  pick(O("mug"), un=("cartoon dog on it",)),
  scene=S(*row("mug", 2, colors=["white", "white"])), out=["defer"],
  note="a print on the mug is a with-phrase the program cannot carry: reported, defer")
I("the shiny spoon on the left",
  pick(O("spoon"), af=["leftmost"], un=("shiny",)),
  scene=S(*row("spoon", 2), cam=False), out=["defer"],
  note="'shiny' has no attribute key (README): reported, the pick defers even though leftmost is clear")

sec(H, "plain", "crowd-5", first=101)
I("its the green mug",
  pick(O("mug", "green")),
  scene=S(*row("mug", 2, colors=["red", "green"])), out=["mug_2"],
  note="'its the' is framing; one green mug")
I("the black stapler",
  pick(O("stapler", "black")),
  scene=S(b("stapler_1", 0.5, 0.2, "black"), b("stapler_2", 0.5, -0.05, "red"), b("tape-dispenser_1", 0.5, -0.3, "black",
                                                                               cat="tape dispenser")),
  out=["stapler_1"],
  note="one black stapler; the black tape dispenser is no stapler")
I("the one thats orange",
  pick(O("object", "orange")),
  scene=S(o("mug_1", 0.5, 0.25, "orange"), o("mug_2", 0.5, 0.0, "blue"), o("bowl_1", 0.5, -0.25, "white")),
  out=["mug_1"],
  note="'the one' without a noun = category object, colour in a relative clause; only mug_1 is orange")
I("plate thats white",
  pick(O("plate", "white")),
  scene=S(*row("plate", 2, y0=0.2, dy=-0.4, colors=["blue", "white"])), out=["plate_2"],
  note="colour in a relative clause; one white plate")
I("the black remote control",
  pick(O("remote control", "black")),
  scene=S(b("remote-control_1", 0.5, 0.2, "silver", cat="remote control"),
          b("remote-control_2", 0.5, -0.2, "black", cat="remote control")),
  out=["remote-control_2"],
  note="the category as said; one black remote control")
I("that pink thing",
  pick(O("object", "pink")),
  scene=S(o("sponge_1", 0.5, 0.25, "pink"), o("sponge_2", 0.5, 0.0, "yellow"), o("cup_1", 0.5, -0.25, "blue")),
  out=["sponge_1"],
  note="'thing' without a noun = category object; only the pink sponge is pink")
I("the keyboard",
  pick(O("keyboard")),
  scene=S(b("keyboard_1", 0.45, 0.0, "black"), b("computer-mouse_1", 0.45, -0.35, "black", cat="computer mouse")),
  out=["keyboard_1"],
  note="one keyboard beside a mouse")

I("the banana that is yellow",
  pick(O("banana", "yellow")),
  scene=S(*row("banana", 3, colors=["green", "yellow", "green"])), out=["banana_2"],
  note="colour in a relative clause; one yellow banana among green ones")
I("white computer mouse",
  pick(O("computer mouse", "white")),
  scene=S(b("computer-mouse_1", 0.5, 0.2, "black", cat="computer mouse"),
          b("computer-mouse_2", 0.5, -0.2, "white", cat="computer mouse")),
  out=["computer-mouse_2"],
  note="the category as said; one white mouse")
I("big blue ball",
  pick(O("ball", "blue", "large")),
  scene=S(o("ball_1", 0.5, 0.25, "blue", size=(0.1, 0.1, 0.1), size_attr="large"),
          o("ball_2", 0.5, 0.0, "blue", size=(0.06, 0.06, 0.06), size_attr="small"),
          o("ball_3", 0.5, -0.25, "red", size=(0.1, 0.1, 0.1), size_attr="large")),
  out=["ball_1"],
  note="'big' -> large; colour and size together leave ball_1")
I("the little red toy car",
  pick(O("toy car", "red", "small")),
  scene=S(o("toy-car_1", 0.5, 0.25, "red", cat="toy car", size_attr="small"),
          o("toy-car_2", 0.5, 0.0, "red", cat="toy car", size=(0.16, 0.08, 0.06), size_attr="large"),
          o("toy-car_3", 0.5, -0.25, "blue", cat="toy car", size_attr="small")),
  out=["toy-car_1"],
  note="'little' -> small (README); the small red toy car")

sec(H, "region", "crowd-5", first=101)
I("cup sitting on the right side of the table",
  pick(O("cup"), on(T("right"))),
  scene=S(table(), o("cup_1", 0.5, 0.3), o("cup_2", 0.5, -0.3), cam=False), out=["cup_2"],
  note="'sitting on' = on; a table region, robot frame only (no camera): the right half is -y, where cup_2 stands")
I("apple in the center of the table",
  pick(O("apple"), on(T("center"))),
  scene=S(table(), o("apple_1", 0.5, 0.0, "red"), o("apple_2", 0.5, 0.45, "red")), out=["apple_1"],
  note="the centre region is frame-free (the middle third): apple_1 is in it, apple_2 near the left edge")

sec(H, "cue-scope", "crowd-5", first=101)
I("leftmost cup from my point of view",
  pick(O("cup"), af=["leftmost"], cue="user"),
  scene=S(*row("cup", 3)), out=["cup_3"],
  note="cue user; no user pose, so the human view reads in the external camera (docs/scene.md): its left is -y")
I("in the picture, the second bowl from the left",
  pick(O("bowl"), af=[("leftmost", 2)], cue="camera"),
  scene=S(*row("bowl", 4)), out=["bowl_3"],
  note="'in the picture' with a side = camera cue; from the camera's left (-y): bowl_4, bowl_3")

sec(H, "frame-conflict", "crowd-5", first=101)
I("the mug on my left, from the robots view",
  pick(O("mug"), af=["leftmost"], conflict=("user", "robot")),
  scene=S(*row("mug", 2), user=True), out=["defer"],
  note="two viewers for one side, neither a correction: frame conflict user / robot; with the user across the "
       "table the two lefts are different mugs, so the frame must be asked")

sec(H, "correction", "crowd-5", first=101)
I("blue cup sorry i meant the green cup",
  pick(O("cup", "green")),
  scene=S(*row("cup", 2, colors=["blue", "green"])), out=["cup_2"],
  note="'sorry i meant' retracts the blue cup; the green one is meant")
I("third plate from the left, no wait, the second",
  pick(O("plate"), af=[("leftmost", 2)]),
  scene=S(*row("plate", 4, y0=0.375, dy=-0.25), cam=False), out=["plate_2"],
  note="a restated ordinal replaces 'third' and keeps the rest (README): second from the left, robot frame")

# ---------------------------------------------------------------------------- crowd-5: deferrals
sec(H, "superlative", "crowd-5", first=101)
I("mug furthest to the left",
  pick(O("mug"), af=["leftmost"]),
  scene=S(*row("mug", 3)), out=["defer"],
  note="no cue and the camera is there: in the robot frame mug_1 is leftmost, in the camera's mug_3, so the "
       "frame must be asked")
sec(H, "ordinal", "crowd-5", first=101)
I("2nd cup from left",
  pick(O("cup"), af=[("leftmost", 2)]),
  scene=S(*row("cup", 4)), out=["defer"],
  note="four cups and the camera: second from the left is cup_2 for the robot, cup_3 for the camera; defer")
sec(H, "attribute", "crowd-5", first=101)
I("the black ceramic bowl",
  pick(O("bowl", "black", m="ceramic")),
  scene=S(o("bowl_1", 0.5, 0.2, "blue", material="ceramic"), o("bowl_2", 0.5, -0.2, "white", material="ceramic")),
  out=["defer"],
  note="no bowl is black: missing-target, never the nearest fit")
sec(H, "plain", "crowd-5", first=101)
I("that red one",
  pick(O("object", "red")),
  scene=S(o("mug_1", 0.5, 0.25, "red"), o("apple_1", 0.5, 0.0, "red"), o("bowl_1", 0.5, -0.25, "white")),
  out=["defer"],
  note="'one' without a noun = category object; a red mug and a red apple both fit: ask")
sec(H, "relation", "crowd-5", first=101)
I("mug beside the bottle",
  pick(O("mug"), nxt(O("bottle"))),
  scene=S(o("bottle_1", 0.5, 0.0), o("mug_1", 0.5, 0.1), o("mug_2", 0.5, -0.1)), out=["defer"],
  note="'beside' = next_to; both mugs stand 2 cm from the bottle's edge, one on each side: a tie, ask")
