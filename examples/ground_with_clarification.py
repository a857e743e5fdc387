"""Ground a frame-ambiguous instruction, answer the clarification question in plain words,
and re-ground the same primitive with the answer as a constraint."""

from pathlib import Path

from refguard import apply_answer, ground_primitive, load_scene, parse, parse_reply

scene = load_scene(Path(__file__).parent / "scenes" / "eggplants_frames.json")
query = parse("pick the eggplant left of the can").primitives[0]

contract = ground_primitive(scene, query)
print(f"{contract.decision} ({contract.reason}): {contract.question}")

answer = parse_reply("from the robot's point of view", n_options=len(contract.options))
contract = ground_primitive(scene, apply_answer(contract, answer, scene))
print(f"{contract.decision} ({contract.reason}): target {contract.target}, kappa {contract.kappa:.2f}")
assert contract.decision == "execute" and contract.target == "eggplant_1"
