"""Heldout2 split (session 4, untouched), part G: more hard cases in the new voices, mixing
constructs (rank + colour + cue, coordination of ranks, ellipsis with "same", plural
pronouns, exclusions of two colours), each scene built so that a wrong reading picks a wrong
object or executes where it must defer. Written from the schema and the README conventions."""
# flake8: noqa
from build import I, sec
from kit import *

H = "heldout2"

sec(H, "ordinal", "warehouse")
I("grab the second tote from the end", pick(O("tote"), af=[("last", 2)]),
  scene=S(*row("tote", 3)), out=["tote_2"],
  note="'from the end' (end not named) = last rank 2; of three in a row (spread along y) that is the middle one from either end")
I("grab the second tote from the end", pick(O("tote"), af=[("last", 2)]),
  scene=S(*row("tote", 4), cam=False), out=["defer"],
  note="of four, the second from one end is tote_2 and from the other tote_3: the end is not said")
sec(H, "ordinal", "elderly")
I("The second white mug from my right, please", pick(O("mug", "white"), af=[("rightmost", 2)], cue="user"),
  scene=S(*row("mug", 5, dy=-0.14, colors=["white", "white", "blue", "white", "white"])), out=["mug_2"],
  note="user across: their right = +y first; white mugs from there: 1, 2, 4, 5")
sec(H, "ordinal", "asr")
I("put the first cup on the left in the sink and the last one on the right on the tray",
  put(O("cup"), in_(O("sink")), af=["leftmost"]), put(O("cup"), on(O("tray")), af=["rightmost"]),
  scene=S(*row("cup", 3, x=0.4), o("sink_1", 0.7, 0.25, size=(0.3, 0.25, 0.12), receptacle=True, graspable=False),
          o("tray_1", 0.7, -0.2), cam=False),
  out=["cup_1", "sink_1", "cup_3", "tray_1"], note="'the last one on the right' = the rightmost cup; robot frame only")
sec(H, "ordinal", "teen-chat")
I("the 2nd red 1 from ur right", pick(O("object", "red"), af=[("rightmost", 2)], cue="robot"),
  scene=S(o("cup_1", 0.45, 0.3, "red"), o("block_1", 0.45, 0.1, "red"), o("ball_1", 0.45, -0.1, "blue"),
          o("can_1", 0.45, -0.3, "red")), out=["block_1"],
  note="'1' = one (no noun); red things from the robot's right: can_1, block_1")

sec(H, "superlative", "lab-tech")
I("the pipette closest to the green rack", pick(O("pipette"), closest(O("rack", "green"))),
  scene=S(o("rack_1", 0.55, 0.3, "green"), o("rack_2", 0.55, -0.3, "white"),
          o("pipette_1", 0.45, 0.18, size=(0.15, 0.01, 0.01)), o("pipette_2", 0.45, -0.2, size=(0.15, 0.01, 0.01))),
  out=["pipette_1"], note="the anchor's colour decides which rack; pipette_2 is nearer the white one")
sec(H, "superlative", "asr")
I("grab the red block closest to the blue bowl", pick(O("block", "red"), closest(O("bowl", "blue"))),
  scene=S(o("bowl_1", 0.5, 0.3, "blue"), o("bowl_2", 0.5, -0.3, "red"), o("block_1", 0.4, 0.15, "red"),
          o("block_2", 0.4, -0.15, "red"), o("block_3", 0.55, 0.18, "green")), out=["block_1"],
  note="block_2 is nearer the red bowl; the green block is nearer the blue bowl but not red")
sec(H, "superlative", "second-language")
I("Which is most small of the cups, this one give me.", pick(O("cup"), af=["smallest"]),
  scene=S(o("cup_1", 0.45, 0.2, size=(0.09, 0.09, 0.11)), o("cup_2", 0.45, 0.0, size=(0.06, 0.06, 0.07)),
          o("cup_3", 0.45, -0.2, size=(0.08, 0.08, 0.1))), out=["cup_2"],
  note="'most small' = smallest; the fronted question names the referent")

sec(H, "middle", "warehouse")
I("grab the middle blue tote", pick(O("tote", "blue"), af=["middle"]),
  scene=S(*row("tote", 5, dy=-0.15, colors=["blue", "gray", "blue", "gray", "blue"])), out=["tote_3"],
  note="blue totes at y .3, 0, -.3: the middle blue one (here also the middle tote)")
I("grab the middle blue tote", pick(O("tote", "blue"), af=["middle"]),
  scene=S(*row("tote", 5, dy=-0.15, colors=["blue", "blue", "gray", "blue", "gray"])), out=["tote_2"],
  note="blue totes at y .3, .15, -.15: the middle blue is tote_2; the middle tote overall is grey")

sec(H, "negation", "asr")
I("the cup thats not red and not blue", pick(O("cup", ex=[X("red"), X("blue")])),
  scene=S(o("cup_1", 0.45, 0.2, "red"), o("cup_2", 0.45, 0.0, "blue"), o("cup_3", 0.45, -0.2, "green")),
  out=["cup_3"], note="two negated colours")
sec(H, "negation", "kitchen")
I("grab the lid that's not on the pot", pick(O("lid"), on(O("pot"), neg=True)),
  scene=S(o("pot_1", 0.55, 0.2), o("lid_1", 0.55, 0.2, z=0.13, size=(0.2, 0.2, 0.02)),
          o("lid_2", 0.4, -0.2, size=(0.2, 0.2, 0.02))), out=["lid_2"], note="lid_1 sits on the pot")

sec(H, "exclusion", "lab-tech")
I("hand me a marker that isn't black or blue", pick(O("marker", ex=[X("black"), X("blue")])),
  scene=S(o("marker_1", 0.45, 0.2, "black"), o("marker_2", 0.45, 0.05, "blue"), o("marker_3", 0.45, -0.1, "red"),
          o("marker_4", 0.45, -0.25, "blue")), out=["marker_3"], note="the only marker left is red")

sec(H, "other", "teen-chat")
I("put the red cup in the sink then the other 1 on the tray", put(O("cup", "red"), in_(O("sink"))),
  put(O("cup", other=True), on(O("tray"))),
  scene=S(o("cup_1", 0.4, 0.2, "red"), o("cup_2", 0.4, -0.05, "white"),
          o("sink_1", 0.7, 0.25, size=(0.3, 0.25, 0.12), receptacle=True, graspable=False), o("tray_1", 0.7, -0.2)),
  out=["cup_1", "sink_1", "cup_2", "tray_1"], note="'the other 1' = the other cup (the noun elided)")

sec(H, "ellipsis", "kitchen")
I("put the apple in the bowl and the pear in the same bowl", put(O("apple"), in_(O("bowl"))), pick(O("pear")),
  place(HELD, in_(DEST)),
  scene=S(o("apple_1", 0.4, 0.2), o("pear_1", 0.4, -0.05), o("bowl_1", 0.68, 0.1)),
  out=["apple_1", "bowl_1", "pear_1", "bowl_1"], note="'the same bowl' = the previous destination")

sec(H, "plural", "kitchen")
I("grab the two spoons and put them in the cup", pick(O("spoon", n=2)), place(HELD, in_(O("cup"))),
  scene=S(o("spoon_1", 0.4, 0.2), o("spoon_2", 0.4, 0.05), o("fork_1", 0.4, -0.1), o("cup_1", 0.68, -0.2)),
  out=[["spoon_1", "spoon_2"], "cup_1", ["spoon_1", "spoon_2"], "cup_1"], note="'them' = the two spoons")
sec(H, "plural", "warehouse")
I("put both red cartons on the pallet", pick(O("carton", "red", n=2)), place(HELD, on(O("pallet"))),
  scene=S(o("carton_1", 0.4, 0.25, "red"), o("carton_2", 0.4, 0.05, "red"), o("carton_3", 0.4, -0.15, "red"),
          o("pallet_1", 0.7, -0.2, size=(0.3, 0.3, 0.03), receptacle=True)), out=["defer"],
  note="three red cartons for 'both'")

sec(H, "relation", "elderly")
I("The coaster underneath the teacup, dear", pick(O("coaster"), under(O("teacup"))),
  scene=S(o("coaster_1", 0.5, 0.15, size=(0.1, 0.1, 0.01)), o("teacup_1", 0.5, 0.15, z=0.05),
          o("coaster_2", 0.45, -0.2, size=(0.1, 0.1, 0.01))), out=["coaster_1"],
  note="the teacup stands on coaster_1; 'dear' is politeness")
sec(H, "relation", "second-language")
I("Give me the fork which is on right side of the plate.", pick(O("fork"), right(O("plate"))),
  scene=S(o("plate_1", 0.5, 0.0), o("fork_1", 0.5, 0.16), o("fork_2", 0.5, -0.16), cam=False), out=["fork_2"],
  note="'on right side of the plate' = right of the plate; robot frame only: -y")

sec(H, "region", "asr")
I("take the red mug from the back left corner of the table", pick(O("mug", "red"), on(T("back_left"))),
  scene=S(o("mug_1", 0.72, 0.36, "red"), o("mug_2", 0.72, 0.2, "blue"), o("mug_3", 0.3, -0.35, "red"), cam=False),
  out=["mug_1"], note="robot frame: back-left = far and +y; the blue mug there is not red")

sec(H, "part", "kitchen")
I("put the green cup in the top drawer", put(O("cup", "green"), in_(O("drawer", part="top drawer"))),
  scene=S(o("cup_1", 0.35, 0.2, "green"), o("cup_2", 0.35, 0.0, "red"),
          o("cabinet_1", 0.62, -0.25, graspable=False),
          o("drawer_1", 0.62, -0.25, cat="drawer", part="top drawer", part_of="cabinet_1", z=0.33, graspable=False,
            receptacle=True),
          o("drawer_2", 0.62, -0.25, cat="drawer", part="bottom drawer", part_of="cabinet_1", z=0.1, graspable=False,
            receptacle=True)), out=["cup_1", "drawer_1"], note="colour picks the cup, the part the drawer")

sec(H, "unparsed", "asr")
I("grab the cup thats got coffee in it", pick(O("cup"), un=["got coffee in it"]),
  scene=S(o("cup_1", 0.45, 0.12), o("cup_2", 0.45, -0.12)), out=["defer"], note="contents have no slot")
sec(H, "unparsed", "warehouse")
I("move the box with the barcode on the side to the cart", put(O("box"), on(O("cart")), un=["barcode on the side"]),
  scene=S(o("box_1", 0.4, 0.15), o("box_2", 0.4, -0.1), o("cart_1", 0.7, -0.2, size=(0.3, 0.2, 0.05), receptacle=True)),
  out=["defer"], note="a printed barcode has no slot: the pick does not execute")

sec(H, "coordination", "second-language")
I("Take the spoon and the fork, both put in drawer.", put(O("spoon"), in_(O("drawer"))), put(O("fork"), in_(O("drawer"))),
  scene=S(o("spoon_1", 0.4, 0.2), o("fork_1", 0.4, 0.0), o("knife_1", 0.4, -0.2),
          o("drawer_1", 0.7, -0.2, receptacle=True, graspable=False)),
  out=["spoon_1", "drawer_1", "fork_1", "drawer_1"], note="'both' refers back to the coordinated pair: no count")

sec(H, "attribute", "lab-tech")
I("grab the glass beaker, not the plastic one", pick(O("beaker", m="glass", ex=[X(m="plastic")])),
  scene=S(o("beaker_1", 0.45, 0.15, material="plastic"), o("beaker_2", 0.45, -0.15, material="glass")),
  out=["beaker_2"], note="material, with an agreeing exclusion")
sec(H, "attribute", "teen-chat")
I("grab the grey hoodie", pick(O("hoodie", "gray")),
  scene=S(o("hoodie_1", 0.45, 0.15, "gray"), o("hoodie_2", 0.45, -0.15, "black")), out=["hoodie_1"],
  note="'grey' -> gray")

sec(H, "verb", "elderly")
I("Would you set the biscuit tin down on the tray", put(O("biscuit tin"), on(O("tray"))),
  scene=S(o("biscuit-tin_1", 0.4, 0.15), o("tray_1", 0.68, -0.15)), out=["biscuit-tin_1", "tray_1"],
  note="'set X down on Y' = put")

sec(H, "pronoun", "asr")
I("set the one youre holding next to the kettle", place(HELD, nxt(O("kettle"))),
  scene=S(o("mug_1", 0.3, 0.0, z=0.3), o("kettle_1", 0.6, -0.15), held="mug_1"), out=["kettle_1"],
  note="'youre' = you're; the held object")

sec(H, "cue-scope", "kitchen")
I("from where i stand, grab the left jar and put it beside the stove",
  pick(O("jar"), af=["leftmost"], cue="user"), place(HELD, nxt(O("stove")), cue="user"),
  scene=S(o("jar_1", 0.45, 0.2), o("jar_2", 0.45, -0.2), o("stove_1", 0.7, 0.0, graspable=False)),
  out=["jar_2", "stove_1"], note="'where i stand' = the user's view (across the table): their left = -y")

sec(H, "comparative", "warehouse")
I("the bigger tote of the two", pick(O("tote"), af=["largest"]),
  scene=S(o("tote_1", 0.45, 0.15, size=(0.2, 0.15, 0.12)), o("tote_2", 0.45, -0.15, size=(0.3, 0.2, 0.15))),
  out=["tote_2"], note="'the bigger of the two' = largest")

sec(H, "verb-unsupported", "warehouse")
I("shrink wrap the pallet", err=True, scene=S(o("pallet_1", 0.6, 0.0, size=(0.3, 0.3, 0.03), receptacle=True)),
  out=["defer"], note="wrapping is not pick and place")
