"""A ROS-style grounding node against ``refguard serve``, runnable without ROS.

The node does what a ROS node in a robot stack would: on every new scene (here from a
fake perception source instead of a topic subscription) it posts the observation to the
service, acts on ``execute`` (here a fake robot instead of an action client), puts
``clarify`` questions to a person (here a scripted answer instead of a UI topic) and
re-observes on ``reobserve``. In a real stack, swap FakeCamera / FakeRobot / ask_person
for your subscriber, action client and operator interface; the service calls stay.

    python examples/ros_style_client.py                # starts a local server itself
    refguard serve &                                   # or: make serve
    python examples/ros_style_client.py --url http://127.0.0.1:8000 --page   # answer at the page
"""

from __future__ import annotations

import argparse
import copy
import json
import time
from pathlib import Path

from refguard.client import Client, ServiceError

SCENE = Path(__file__).parent / "scenes" / "eggplants_frames.json"


class FakeCamera:
    """Stands in for a perception topic: the latest refguard.scene/v1 observation."""

    def __init__(self, path: Path):
        self.world = json.loads(path.read_text())

    def latest(self) -> dict:
        return copy.deepcopy(self.world)


class FakeRobot:
    """Stands in for a pick/place action server: it changes the fake world."""

    def __init__(self, camera: FakeCamera):
        self.camera = camera

    def execute(self, contract: dict) -> None:
        w = self.camera.world
        objs = {o["id"]: o for o in w["objects"]}
        if contract["action"] == "pick":
            w["held"] = contract["target"]
        else:
            held, dest = objs[contract["target"]], objs[contract["referent"]]
            held["position"] = [dest["position"][0], dest["position"][1],
                                dest["position"][2] + dest["size"][2] / 2 + held["size"][2] / 2]
            w["held"] = None
        print(f"  robot: {contract['action']} {contract['target']}"
              + (f" -> {contract['referent']}" if contract["action"] == "place" else ""))


def ask_person(question: dict) -> str:
    """Stands in for the operator UI (or the browser page at / on the same server)."""
    reply = "from the robot's point of view"
    print(f"  robot asks: {question['text']}\n  person: {reply}")
    return reply


def wait_for_page(client: Client, session) -> None:
    """Leave the question to the person at the browser page: poll until someone answers."""
    print(f"  robot asks: {session.question['text']}\n  answer it at {client.base_url}/?session={session.id}")
    while session.status == "clarify":
        time.sleep(0.5)
        session.refresh()


def spin(client: Client, instruction: str, camera: FakeCamera, robot: FakeRobot, *, rate_hz: float = 10.0,
         max_cycles: int = 50, page: bool = False) -> str:
    """The node's loop; returns the final status."""
    session = client.session(camera.latest(), instruction)
    period = 1.0 / rate_hz
    for _ in range(max_cycles):
        status = session.status
        print(f"status: {status}")
        if status == "execute":
            robot.execute(session.cleared[0])        # one primitive, then observe again
            session.push_scene(camera.latest(), executed=1)
        elif status == "clarify" and page:
            wait_for_page(client, session)
        elif status == "clarify":
            session.answer(ask_person(session.question))
        elif status == "reobserve":
            session.push_scene(camera.latest(), executed=0)
        else:                                        # done, abort or error
            break
        time.sleep(period)
    print(f"final: {session.status}; history: {[h['event'] for h in session.history()]}")
    session.close()
    return session.status


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--url", default=None, help="a running refguard serve (default: start one here)")
    ap.add_argument("--token", default=None)
    ap.add_argument("--page", action="store_true", help="wait for a person to answer at the browser page")
    ap.add_argument("--instruction", default="pick the eggplant left of the can and put it in the bowl")
    args = ap.parse_args()
    server = None
    if args.url is None:
        try:
            from refguard.serve import ServeConfig
            from refguard.serve.app import ThreadedServer
        except ImportError as e:
            print(f"error: starting a local server needs the serve extra (pip install 'refguard[serve]'): {e}")
            return 1
        server = ThreadedServer(ServeConfig(port=0, token=args.token)).start()
        args.url = server.url
    try:
        camera = FakeCamera(SCENE)
        status = spin(Client(args.url, token=args.token), args.instruction, camera, FakeRobot(camera),
                      page=args.page)
    except (ConnectionError, ServiceError) as e:
        print(f"error: {e}")
        return 1
    finally:
        if server is not None:
            server.stop()
    return 0 if status == "done" else 1


if __name__ == "__main__":
    raise SystemExit(main())
