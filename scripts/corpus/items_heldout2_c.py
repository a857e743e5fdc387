"""Heldout2 split (session 4, untouched), part C: regions, parts, relations, multi-word
(free-text detector) names, attributes. Written from the schema and the README conventions only."""
# flake8: noqa
from build import I, sec
from kit import *

H = "heldout2"

# --------------------------------------------------------------- regions
sec(H, "region", "asr")
I("grab the cup from the middle of the table", pick(O("cup"), on(T("center"))),
  scene=S(o("cup_1", 0.5, 0.0), o("cup_2", 0.32, 0.35), o("cup_3", 0.7, -0.35)), out=["cup_1"],
  note="the table center is frame-free; only cup_1 stands there")
I("take the apple from the write side of the table", pick(O("apple"), on(T("right"))),
  scene=S(o("apple_1", 0.5, 0.32), o("apple_2", 0.5, -0.32), cam=False), out=["apple_2"],
  note="homophone 'write' = right; robot frame only: right = -y")
I("move the bowl to the left side of the table", put(O("bowl"), on(T("left"))))

sec(H, "region", "warehouse")
I("take the box in the back right corner of the table", pick(O("box"), on(T("back_right"))),
  scene=S(o("box_1", 0.72, -0.38), o("box_2", 0.3, 0.35), o("box_3", 0.5, 0.0), cam=False), out=["box_1"],
  note="robot frame: back = far (+x), right = -y")
I("put the tote in the front left corner of the table", put(O("tote"), on(T("front_left"))))
I("the carton at the back of the table, grab it", pick(O("carton"), on(T("back"))),
  scene=S(o("carton_1", 0.3, 0.1), o("carton_2", 0.72, -0.05), cam=False), out=["carton_2"],
  note="'of the table' keeps the region; robot frame only")

sec(H, "region", "elderly")
I("Put the vase in the center of the table, please", put(O("vase"), on(T("center"))))
I("Would you fetch the spectacles case from the front of the table", pick(O("spectacles case"), on(T("front"))),
  scene=S(o("spectacles-case_1", 0.28, 0.05), o("spectacles-case_2", 0.7, 0.1), cam=False),
  out=["spectacles-case_1"], note="front of the table in the robot frame: near the robot")

sec(H, "region", "teen-chat")
I("put the bottle on the right side of the table from ur view", put(O("bottle"), on(T("right")), cue="robot"),
  note="'ur view' = your view: robot")
I("grab the mug from the left side of the table from my pov", pick(O("mug"), on(T("left")), cue="user"),
  scene=S(o("mug_1", 0.5, 0.32), o("mug_2", 0.5, -0.32)), out=["mug_2"],
  note="my pov = the user across the table: their left = -y")

sec(H, "region", "second-language")
I("Put the book on table left side.", put(O("book"), on(T("left"))), note="'table left side' = the left side of the table")
I("Take the pen from center of table.", pick(O("pen"), on(T("center"))),
  scene=S(o("pen_1", 0.5, 0.02), o("pen_2", 0.35, -0.33)), out=["pen_1"], note="article drops")

sec(H, "region", "kitchen")
I("grab the jar from the front of the table", pick(O("jar"), on(T("front"))),
  scene=S(o("jar_1", 0.3, 0.0), o("jar_2", 0.7, 0.05), cam=False), out=["jar_1"], note="robot frame: front = near")
I("put the bread on the back left of the table", put(O("bread"), on(T("back_left"))))

sec(H, "region", "crowd")
I("pick the block at the front left of the table", pick(O("block"), on(T("front_left"))),
  scene=S(o("block_1", 0.3, 0.35), o("block_2", 0.7, 0.35), o("block_3", 0.3, -0.35), cam=False), out=["block_1"],
  note="robot frame: front-left = near and +y")
I("pick the block at the front left of the table", pick(O("block"), on(T("front_left"))),
  scene=S(o("block_1", 0.3, 0.35), o("block_2", 0.7, 0.35), o("block_3", 0.3, -0.35), o("block_4", 0.7, -0.35)),
  out=["defer"], note="robot: block_1; camera across: its front-left is the far -y corner, block_4")

# --------------------------------------------------------------- parts
shelving = [o("shelving-unit_1", 0.65, -0.15, cat="shelving unit", size=(0.35, 0.4, 0.45), graspable=False),
            o("shelf_1", 0.65, -0.15, cat="shelf", part="top shelf", part_of="shelving-unit_1", z=0.4,
              size=(0.35, 0.4, 0.02), graspable=False, receptacle=True),
            o("shelf_2", 0.65, -0.15, cat="shelf", part="bottom shelf", part_of="shelving-unit_1", z=0.1,
              size=(0.35, 0.4, 0.02), graspable=False, receptacle=True)]
stove4 = [o("stove_1", 0.6, -0.1, size=(0.4, 0.4, 0.05), graspable=False),
          o("burner_1", 0.5, 0.0, cat="burner", part="front left burner", part_of="stove_1", z=0.055, graspable=False,
            receptacle=True),
          o("burner_2", 0.7, 0.0, cat="burner", part="back left burner", part_of="stove_1", z=0.055, graspable=False,
            receptacle=True),
          o("burner_3", 0.5, -0.2, cat="burner", part="front right burner", part_of="stove_1", z=0.055, graspable=False,
            receptacle=True),
          o("burner_4", 0.7, -0.2, cat="burner", part="back right burner", part_of="stove_1", z=0.055, graspable=False,
            receptacle=True)]
cab3 = [o("cabinet_1", 0.62, -0.25, graspable=False),
        o("drawer_1", 0.62, -0.25, cat="drawer", part="top drawer", part_of="cabinet_1", z=0.33, graspable=False,
          receptacle=True),
        o("drawer_2", 0.62, -0.25, cat="drawer", part="middle drawer", part_of="cabinet_1", z=0.2, graspable=False,
          receptacle=True),
        o("drawer_3", 0.62, -0.25, cat="drawer", part="bottom drawer", part_of="cabinet_1", z=0.07, graspable=False,
          receptacle=True)]

sec(H, "part", "warehouse")
I("put the tote on the top shelf of the shelving unit",
  put(O("tote"), on(O("shelf", part="top shelf", of=O("shelving unit")))),
  scene=S(o("tote_1", 0.35, 0.2), *shelving), out=["tote_1", "shelf_1"], note="a declared part of the shelving unit")
I("take the box off the bottom shelf", pick(O("box"), on(O("shelf", part="bottom shelf"))),
  scene=S(*shelving, o("box_1", 0.65, -0.1, z=0.19), o("box_2", 0.65, -0.2, z=0.49)), out=["box_1"],
  note="box_1 stands on the bottom shelf (z .11-.27), box_2 on the top shelf")
I("put the carton on the middle shelf", put(O("carton"), on(O("shelf", part="middle shelf"))),
  scene=S(o("carton_1", 0.35, 0.2), *shelving), out=["carton_1", "defer"],
  note="the shelving unit declares a top and a bottom shelf only: missing anchor")

sec(H, "part", "kitchen")
I("put the saucepan on the back left burner", put(O("saucepan"), on(O("burner", part="back left burner"))),
  scene=S(o("saucepan_1", 0.35, 0.25), *stove4), out=["saucepan_1", "burner_2"], note="one of four declared burners")
I("move the kettle onto the stove's front right burner",
  put(O("kettle"), on(O("burner", part="front right burner", of=O("stove")))),
  scene=S(o("kettle_1", 0.35, 0.25), *stove4[:3]), out=["kettle_1", "defer"],
  note="this stove declares no front right burner: missing anchor")
I("grab the pot off the front left burner", pick(O("pot"), on(O("burner", part="front left burner"))),
  scene=S(*stove4, o("pot_1", 0.5, 0.0, z=0.12), o("pot_2", 0.7, -0.2, z=0.12)), out=["pot_1"],
  note="two pots, each on a burner: the part decides")

sec(H, "part", "elderly")
I("Could you put the pill bottle in the top drawer of the dresser",
  put(O("pill bottle"), in_(O("drawer", part="top drawer", of=O("dresser")))),
  scene=S(o("pill-bottle_1", 0.35, 0.2), o("dresser_1", 0.62, -0.25, graspable=False),
          o("drawer_1", 0.62, -0.25, cat="drawer", part="top drawer", part_of="dresser_1", z=0.33, graspable=False,
            receptacle=True),
          o("drawer_2", 0.62, -0.25, cat="drawer", part="bottom drawer", part_of="dresser_1", z=0.1, graspable=False,
            receptacle=True)), out=["pill-bottle_1", "drawer_1"], note="the dresser's top drawer")

sec(H, "part", "asr")
I("put the spoon in the left compartment of the caddy",
  put(O("spoon"), in_(O("compartment", part="left compartment", of=O("caddy")))),
  scene=S(o("spoon_1", 0.35, 0.2), o("caddy_1", 0.62, -0.15, size=(0.3, 0.4, 0.1), graspable=False),
          o("compartment_1", 0.62, -0.05, size=(0.3, 0.2, 0.1), part="left compartment", part_of="caddy_1",
            graspable=False, receptacle=True),
          o("compartment_2", 0.62, -0.25, size=(0.3, 0.2, 0.1), part="right compartment", part_of="caddy_1",
            graspable=False, receptacle=True)), out=["spoon_1", "compartment_1"],
  note="the part name is the scene's own label: no frame is read")

sec(H, "part", "second-language")
I("Put the bowl into drawer of cabinet, the middle one.",
  put(O("bowl"), in_(O("drawer", part="middle drawer", of=O("cabinet")))),
  scene=S(o("bowl_1", 0.35, 0.2), *cab3), out=["bowl_1", "drawer_2"],
  note="'drawer of cabinet, the middle one' = the cabinet's middle drawer")

sec(H, "part", "lab-tech")
I("put the screwdriver in the top tray of the toolbox",
  put(O("screwdriver"), in_(O("tray", part="top tray", of=O("toolbox")))),
  scene=S(o("screwdriver_1", 0.35, 0.2, size=(0.18, 0.03, 0.03)), o("toolbox_1", 0.62, -0.2, size=(0.4, 0.2, 0.2),
          graspable=False),
          o("tray_1", 0.62, -0.2, cat="tray", part="top tray", part_of="toolbox_1", z=0.19, size=(0.38, 0.18, 0.03),
            graspable=False, receptacle=True),
          o("tray_2", 0.3, 0.35)), out=["screwdriver_1", "tray_1"],
  note="tray_2 is a loose tray; the toolbox's part is tray_1")

sec(H, "part", "teen-chat")
I("grab the can from the bottom drawer", pick(O("can"), in_(O("drawer", part="bottom drawer"))),
  scene=S(*cab3, o("can_1", 0.62, -0.25, z=0.1), o("can_2", 0.4, 0.2)), out=["can_1"],
  note="can_1 is in the bottom drawer; 'from' a container = in")

# --------------------------------------------------------------- relations
sec(H, "relation", "asr")
I("pick up the cup next to the kettle", pick(O("cup"), nxt(O("kettle"))),
  scene=S(o("kettle_1", 0.5, 0.2), o("cup_1", 0.5, 0.07), o("cup_2", 0.45, -0.3)), out=["cup_1"],
  note="cup_1 stands beside the kettle")
I("grab the fork left of the plate", pick(O("fork"), left(O("plate"))),
  scene=S(o("plate_1", 0.5, 0.0), o("fork_1", 0.5, 0.16), o("fork_2", 0.5, -0.16), cam=False), out=["fork_1"],
  note="robot frame only: left = +y")
I("take the apple by the lemon", pick(O("apple"), near(O("lemon"))),
  scene=S(o("lemon_1", 0.45, -0.2), o("apple_1", 0.45, -0.08), o("apple_2", 0.5, 0.3)), out=["apple_1"],
  note="'by' = near")

sec(H, "relation", "elderly")
I("The cup behind the teapot, would you hand it over", pick(O("cup"), behind(O("teapot"))),
  scene=S(o("teapot_1", 0.5, 0.0), o("cup_1", 0.66, 0.0), o("cup_2", 0.34, 0.05), cam=False), out=["cup_1"],
  note="robot frame only: behind = farther from the robot; handing over is the pick")

sec(H, "relation", "teen-chat")
I("grab the can thats in front of the box", pick(O("can"), front(O("box"))),
  scene=S(o("box_1", 0.55, 0.1), o("can_1", 0.4, 0.1), o("can_2", 0.7, -0.1), cam=False), out=["can_1"],
  note="robot frame only: in front = nearer the robot")
I("grab the can thats in front of the box", pick(O("can"), front(O("box"))),
  scene=S(o("box_1", 0.55, 0.1), o("can_1", 0.4, 0.1), o("can_2", 0.7, 0.1)), out=["defer"],
  note="camera across: its front of the box is can_2; the robot's is can_1")

sec(H, "relation", "warehouse")
I("take the box under the tote", pick(O("box"), under(O("tote"))),
  scene=S(o("box_1", 0.5, 0.2), o("tote_1", 0.5, 0.2, z=0.2), o("box_2", 0.45, -0.2)), out=["box_1"],
  note="the tote rests on box_1")

sec(H, "relation", "second-language")
I("Take the spoon that is near of the bowl.", pick(O("spoon"), near(O("bowl"))),
  scene=S(o("bowl_1", 0.5, -0.2), o("spoon_1", 0.5, -0.05), o("spoon_2", 0.45, 0.32)), out=["spoon_1"],
  note="'near of' = near")

sec(H, "relation", "lab-tech")
I("grab the beaker between the flask and the burette", pick(O("beaker"), *between(O("flask"), O("burette"))),
  scene=S(o("flask_1", 0.5, 0.3), o("burette_1", 0.5, 0.0, size=(0.03, 0.03, 0.4)), o("beaker_1", 0.5, 0.15),
          o("beaker_2", 0.5, -0.25)), out=["beaker_1"], note="beaker_1 sits between the two")

sec(H, "relation", "kitchen")
I("grab the garlic on the cutting board", pick(O("garlic"), on(O("cutting board"))),
  scene=S(o("cutting-board_1", 0.55, 0.15, size=(0.3, 0.2, 0.02), receptacle=True), o("garlic_1", 0.55, 0.15, z=0.06),
          o("garlic_2", 0.4, -0.2, size=(0.05, 0.05, 0.05))), out=["garlic_1"], note="garlic_1 lies on the board")

sec(H, "relation", "crowd")
I("pick the green cup on the right of the red plate", pick(O("cup", "green"), right(O("plate", "red"))),
  scene=S(o("plate_1", 0.5, 0.2, "red"), o("plate_2", 0.5, -0.2, "blue"), o("cup_1", 0.5, 0.05, "green"),
          o("cup_2", 0.5, 0.36, "green"), cam=False), out=["cup_1"],
  note="robot frame: cup_1 is right (-y) of the red plate, cup_2 left of it")
I("the block on top of the blue block", pick(O("block"), on(O("block", "blue"))),
  scene=S(o("block_1", 0.5, 0.1, "blue"), o("block_2", 0.5, 0.1, "red", z=0.075), o("block_3", 0.45, -0.2, "red")),
  out=["block_2"], note="block_2 is stacked on the blue block")

# --------------------------------------------------------------- multi-word names
sec(H, "multiword", "lab-tech")
I("grab the erlenmeyer flask", pick(O("erlenmeyer flask")),
  scene=S(o("erlenmeyer-flask_1", 0.45, 0.15), o("volumetric-flask_1", 0.45, -0.15)), out=["erlenmeyer-flask_1"],
  note="two flasks told apart by their names")
I("pass me the needle nose pliers", pick(O("needle nose pliers")),
  scene=S(o("needle-nose-pliers_1", 0.45, 0.15), o("slip-joint-pliers_1", 0.45, -0.15)),
  out=["needle-nose-pliers_1"], note="one tool, not a plural")
I("grab the duct tape", pick(O("duct tape")),
  scene=S(o("duct-tape_1", 0.45, 0.15), o("masking-tape_1", 0.45, -0.15)), out=["duct-tape_1"],
  note="two tapes: the full name decides")
I("put the graduated cylinder next to the beaker", put(O("graduated cylinder"), nxt(O("beaker"))),
  scene=S(o("graduated-cylinder_1", 0.4, 0.2, size=(0.05, 0.05, 0.25)), o("cylinder_1", 0.4, -0.1),
          o("beaker_1", 0.65, 0.0)), out=["graduated-cylinder_1", "beaker_1"],
  note="the plain cylinder is a different object")

sec(H, "multiword", "kitchen")
I("hand me the measuring cup", pick(O("measuring cup")),
  scene=S(o("measuring-cup_1", 0.45, 0.15), o("cup_1", 0.45, -0.15)), out=["measuring-cup_1"],
  note="the exact phrase beats the head noun 'cup'")
I("put the olive oil next to the stove", put(O("olive oil"), nxt(O("stove"))),
  scene=S(o("olive-oil_1", 0.4, 0.2), o("vinegar_1", 0.4, 0.0), o("stove_1", 0.65, -0.2, graspable=False)),
  out=["olive-oil_1", "stove_1"], note="free-text category")
I("grab the soy sauce", pick(O("soy sauce")),
  scene=S(o("soy-sauce_1", 0.45, 0.15), o("fish-sauce_1", 0.45, -0.15)), out=["soy-sauce_1"],
  note="two sauces: the modifier is part of the name")
I("grab the skillet", pick(O("skillet")), scene=S(o("pan_1", 0.45, 0.15), o("pot_1", 0.45, -0.15)), out=["pan_1"],
  note="'skillet' is a lexicon synonym of pan")

sec(H, "multiword", "warehouse")
I("grab the tape gun", pick(O("tape gun")),
  scene=S(o("tape-gun_1", 0.45, 0.15), o("tape_1", 0.45, -0.15)), out=["tape-gun_1"], note="not the tape")
I("put the bubble wrap in the tote", put(O("bubble wrap"), in_(O("tote"))),
  scene=S(o("bubble-wrap_1", 0.4, 0.2), o("tote_1", 0.65, -0.15, size=(0.3, 0.2, 0.15), receptacle=True)), out=["bubble-wrap_1", "tote_1"],
  note="free-text category")
I("grab the label printer", pick(O("label printer")))

sec(H, "multiword", "elderly")
I("Could you pass me the tea caddy", pick(O("tea caddy")),
  scene=S(o("tea-caddy_1", 0.45, 0.15), o("caddy_1", 0.45, -0.15)), out=["tea-caddy_1"],
  note="a tea caddy, not a desk caddy")
I("Fetch the hot water bottle for me", pick(O("hot water bottle")),
  scene=S(o("hot-water-bottle_1", 0.45, 0.15), o("water-bottle_1", 0.45, -0.15)), out=["hot-water-bottle_1"],
  note="'water bottle' is a different object")
I("Pass me the aubergine, would you", pick(O("aubergine")),
  scene=S(o("eggplant_1", 0.45, 0.15), o("zucchini_1", 0.45, -0.15)), out=["eggplant_1"],
  note="'aubergine' is a lexicon synonym of eggplant")

sec(H, "multiword", "asr")
I("pick up the peanut butter jar", pick(O("peanut butter jar")),
  scene=S(o("peanut-butter-jar_1", 0.45, 0.15), o("jam-jar_1", 0.45, -0.15)), out=["peanut-butter-jar_1"],
  note="two jars told apart by name")
I("pick up the coffee mug", pick(O("coffee mug")), scene=S(o("mug_1", 0.45, 0.15), o("glass_1", 0.45, -0.15)),
  out=["mug_1"], note="'coffee mug' is a lexicon synonym of mug")

sec(H, "multiword", "teen-chat")
I("grab the phone charger", pick(O("phone charger")),
  scene=S(o("phone-charger_1", 0.45, 0.15), o("phone_1", 0.45, -0.15)), out=["phone-charger_1"],
  note="'phone' here names the charger, not the phone")
I("put the game controller on the shelf", put(O("game controller"), on(O("shelf"))))

sec(H, "multiword", "crowd")
I("pick up the cereal box", pick(O("cereal box")),
  scene=S(o("cereal-box_1", 0.45, 0.15), o("cracker-box_1", 0.45, -0.15)), out=["cereal-box_1"],
  note="two boxes told apart by name")
I("put the sweet potato in the basket", put(O("sweet potato"), in_(O("basket"))),
  scene=S(o("sweet-potato_1", 0.4, 0.2), o("potato_1", 0.4, 0.0), o("basket_1", 0.65, -0.2)),
  out=["sweet-potato_1", "basket_1"], note="the potato is a near-category, not the sweet potato")

sec(H, "multiword", "second-language")
I("Give me tissue box, please.", pick(O("tissue box")), note="article drop; a free-text category")

# --------------------------------------------------------------- attributes
sec(H, "attribute", "asr")
I("grab the blew cup", pick(O("cup", "blue")),
  scene=S(o("cup_1", 0.45, 0.15, "blue"), o("cup_2", 0.45, -0.15, "red")), out=["cup_1"],
  note="homophone 'blew' = blue")
I("pick up the read block", pick(O("block", "red")),
  scene=S(o("block_1", 0.45, 0.15, "green"), o("block_2", 0.45, -0.15, "red")), out=["block_2"],
  note="homophone 'read' = red")

sec(H, "attribute", "elderly")
I("The cream-coloured teacup, please", pick(O("teacup", "white")),
  scene=S(o("teacup_1", 0.45, 0.15, "white"), o("teacup_2", 0.45, -0.15, "blue")), out=["teacup_1"],
  note="'cream-coloured' is a synonym of white: the canonical colour")
I("the little porcelain dish", pick(O("dish", s="small", m="ceramic")),
  scene=S(o("dish_1", 0.45, 0.15, size_attr="small", material="ceramic"),
          o("dish_2", 0.45, -0.15, size_attr="small", material="glass")), out=["dish_1"],
  note="'porcelain' -> ceramic, 'little' -> small")

sec(H, "attribute", "teen-chat")
I("grab the navy mug", pick(O("mug", "blue")),
  scene=S(o("mug_1", 0.45, 0.15, "blue"), o("mug_2", 0.45, -0.15, "black")), out=["mug_1"],
  note="'navy' -> blue")
I("the big red 1", pick(O("object", "red", s="large")),
  scene=S(o("ball_1", 0.45, 0.2, "red", size_attr="large"), o("ball_2", 0.45, 0.0, "red", size_attr="small"),
          o("block_1", 0.45, -0.2, "blue", size_attr="large")), out=["ball_1"],
  note="'1' = one: category object; red and large")

sec(H, "attribute", "warehouse")
I("grab the plastic tote", pick(O("tote", m="plastic")),
  scene=S(o("tote_1", 0.45, 0.15, material="plastic"), o("tote_2", 0.45, -0.15, material="fabric")), out=["tote_1"],
  note="material decides")
I("take the large carton", pick(O("carton", s="large")),
  scene=S(o("carton_1", 0.45, 0.15, size_attr="small"), o("carton_2", 0.45, -0.15, size_attr="large")),
  out=["carton_2"], note="the detector's size word")

sec(H, "attribute", "second-language")
I("Take the cup red.", pick(O("cup", "red")),
  scene=S(o("cup_1", 0.45, 0.15, "blue"), o("cup_2", 0.45, -0.15, "red")), out=["cup_2"],
  note="adjective after the noun (Romance order)")
I("Take the block of wood.", pick(O("block", m="wood")),
  scene=S(o("block_1", 0.45, 0.15, material="plastic"), o("block_2", 0.45, -0.15, material="wood")), out=["block_2"],
  note="'block of wood' = wooden block")

sec(H, "attribute", "lab-tech")
I("grab the metal spatula", pick(O("spatula", m="metal")),
  scene=S(o("spatula_1", 0.45, 0.15, material="metal"), o("spatula_2", 0.45, -0.15, material="plastic")),
  out=["spatula_1"], note="material decides")

sec(H, "attribute", "kitchen")
I("hand me the wooden spoon", pick(O("spoon", m="wood")),
  scene=S(o("spoon_1", 0.45, 0.15, material="metal"), o("spoon_2", 0.45, -0.15, material="wood")), out=["spoon_2"],
  note="'wooden' -> wood")
I("grab the stainless bowl", pick(O("bowl", m="metal")),
  scene=S(o("bowl_1", 0.45, 0.15, material="metal"), o("bowl_2", 0.45, -0.15, material="glass")), out=["bowl_1"],
  note="'stainless' -> metal")

sec(H, "attribute", "crowd")
I("pick the small green ball", pick(O("ball", "green", "small")),
  scene=S(o("ball_1", 0.45, 0.2, "green", size_attr="large"), o("ball_2", 0.45, 0.0, "green", size_attr="small"),
          o("ball_3", 0.45, -0.2, "red", size_attr="small")), out=["ball_2"], note="both words must hold")
I("grab the purple cup", pick(O("cup", "purple")),
  scene=S(o("cup_1", 0.45, 0.15, "red"), o("cup_2", 0.45, -0.15, "blue")), out=["defer"],
  note="no purple cup: missing target, never the nearest fit")
I("get the pink plate", pick(O("plate", "pink")), scene=S(o("plate_1", 0.5, 0.0, "white")), out=["defer"],
  note="the only plate is white: missing target")
