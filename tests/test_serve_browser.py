"""The page at / in headless Chromium (Debian's ``chromium`` + ``chromium-driver``, driven
with selenium): load an example scene, type an ambiguous instruction, see the question,
click an option, see the execute decision; a screenshot goes to the test's tmp folder
(the question, then the execute decision; the question's copy goes to
docs/img/serve_page.png when REFGUARD_UPDATE_SCREENSHOT=1).

Chromium is installed by this test's setup when it is missing and we are root with
apt-get (``apt-get update && apt-get install -y chromium chromium-driver``, once, under a
file lock so parallel workers do not race); the test skips, saying why, only where that
is impossible (not root, no apt-get, or the install failed).
"""

from __future__ import annotations

import fcntl
import os
import shutil
import subprocess
from pathlib import Path

import pytest

pytest.importorskip("fastapi", reason="the serve extra (fastapi, uvicorn) is not installed")
webdriver = pytest.importorskip("selenium.webdriver", reason="selenium (dev extra) is not installed")

from refguard.serve import ServeConfig  # noqa: E402
from refguard.serve.app import ThreadedServer  # noqa: E402

ROOT = Path(__file__).resolve().parents[1]


def _binaries() -> tuple[str | None, str | None]:
    return shutil.which("chromium"), shutil.which("chromedriver")


def ensure_chromium() -> tuple[str, str]:
    """Paths of chromium and chromedriver, installing Debian's packages when root."""
    browser, driver = _binaries()
    if browser and driver:
        return browser, driver
    if not hasattr(os, "geteuid") or os.geteuid() != 0:
        pytest.skip("Chromium is not installed and this user cannot install it: run "
                    "`apt-get install chromium chromium-driver` as root")
    if shutil.which("apt-get") is None:
        pytest.skip("Chromium is not installed and there is no apt-get to install it with")
    env = dict(os.environ, DEBIAN_FRONTEND="noninteractive")
    with open("/tmp/refguard-chromium-install.lock", "w") as lock:
        fcntl.flock(lock, fcntl.LOCK_EX)  # one xdist worker installs, the other waits
        browser, driver = _binaries()
        if not (browser and driver):
            for cmd in (["apt-get", "update", "-qq"],
                        ["apt-get", "install", "-y", "-qq", "--no-install-recommends", "chromium",
                         "chromium-driver"]):
                r = subprocess.run(cmd, capture_output=True, text=True, env=env, timeout=1200)
                if r.returncode != 0:
                    pytest.skip(f"Chromium could not be installed: `{' '.join(cmd)}` failed: "
                                f"{(r.stderr or r.stdout).strip()[-300:]}")
        browser, driver = _binaries()
    if not (browser and driver):
        pytest.skip("Chromium could not be installed (apt-get finished but chromium / chromedriver are missing)")
    return browser, driver


@pytest.fixture(scope="module")
def browser():
    path, driver_path = ensure_chromium()
    from selenium.webdriver.chrome.service import Service
    opts = webdriver.ChromeOptions()
    opts.binary_location = path
    for a in ("--headless=new", "--no-sandbox", "--disable-gpu", "--disable-dev-shm-usage",
              "--window-size=1500,1000", "--no-first-run", "--disable-extensions"):
        opts.add_argument(a)
    drv = webdriver.Chrome(service=Service(executable_path=driver_path), options=opts)
    drv.set_page_load_timeout(60)
    yield drv
    drv.quit()


@pytest.fixture(scope="module")
def server():
    with ThreadedServer(ServeConfig(port=0)) as srv:
        yield srv


def test_page_clarify_then_execute(browser, server, tmp_path):
    from selenium.webdriver.common.by import By
    from selenium.webdriver.support import expected_conditions as EC
    from selenium.webdriver.support.ui import Select, WebDriverWait
    wait = WebDriverWait(browser, 30)
    browser.get(server.url + "/")
    wait.until(lambda d: d.execute_script("return document.body.dataset.ready") == "1")
    assert not browser.find_element(By.ID, "error").text
    Select(browser.find_element(By.ID, "scene-select")).select_by_value("eggplants_frames")
    wait.until(lambda d: d.find_element(By.ID, "scene-select").get_attribute("data-loaded") == "eggplants_frames")
    # the top-down plot draws every object of the scene
    assert len(browser.find_elements(By.CSS_SELECTOR, "#topdown-svg polygon")) == 4
    box = browser.find_element(By.ID, "instruction")
    box.clear()
    box.send_keys("pick the eggplant left of the can")
    browser.find_element(By.ID, "ground-btn").click()
    wait.until(EC.text_to_be_present_in_element((By.ID, "status"), "clarify"))
    question = browser.find_element(By.ID, "question").text
    assert question.startswith("Which eggplant") and "robot's view" in question
    options = browser.find_elements(By.CSS_SELECTOR, "#options .option-btn")
    assert [o.text for o in options] == ["1. from the robot's view", "2. from the camera's view"]
    wait.until(lambda d: d.execute_script(
        "const i = document.querySelector('#views img'); return !!i && i.complete && i.naturalWidth > 0"))
    asked = tmp_path / "serve_page_question.png"
    assert browser.save_screenshot(str(asked)) and asked.stat().st_size > 10_000
    options[0].click()
    wait.until(EC.text_to_be_present_in_element((By.ID, "status"), "execute"))
    assert "eggplant_1" in browser.find_element(By.ID, "reason").text
    assert browser.find_element(By.ID, "question-box").get_attribute("hidden") is not None
    # the camera view (overlay code) loaded, and the history shows the loop
    wait.until(lambda d: d.execute_script(
        "const i = document.querySelector('#views img'); return !!i && i.complete && i.naturalWidth > 0"))
    wait.until(lambda d: len(d.find_elements(By.CSS_SELECTOR, "#history li")) == 2)
    hist = [li.text for li in browser.find_elements(By.CSS_SELECTOR, "#history li")]
    assert hist[0].endswith("create -> clarify") and hist[1].endswith("answer option 1 -> execute")
    shot = tmp_path / "serve_page.png"
    assert browser.save_screenshot(str(shot)) and shot.stat().st_size > 10_000
    if os.environ.get("REFGUARD_UPDATE_SCREENSHOT") == "1":
        dest = ROOT / "docs" / "img" / "serve_page.png"
        dest.parent.mkdir(parents=True, exist_ok=True)
        shutil.copyfile(asked, dest)  # the README shows the question being asked


def test_page_free_text_reply(browser, server):
    from selenium.webdriver.common.by import By
    from selenium.webdriver.common.keys import Keys
    from selenium.webdriver.support import expected_conditions as EC
    from selenium.webdriver.support.ui import Select, WebDriverWait
    wait = WebDriverWait(browser, 30)
    browser.get(server.url + "/")
    wait.until(lambda d: d.execute_script("return document.body.dataset.ready") == "1")
    Select(browser.find_element(By.ID, "scene-select")).select_by_value("eggplants_frames")
    wait.until(lambda d: d.find_element(By.ID, "scene-select").get_attribute("data-loaded") == "eggplants_frames")
    browser.find_element(By.ID, "instruction").send_keys("pick the eggplant left of the can" + Keys.ENTER)
    wait.until(EC.text_to_be_present_in_element((By.ID, "status"), "clarify"))
    browser.find_element(By.ID, "reply").send_keys("hmm")
    browser.find_element(By.ID, "reply-btn").click()
    wait.until(EC.text_to_be_present_in_element((By.ID, "notice"), "did not understand"))
    browser.find_element(By.ID, "reply").send_keys("from the camera's view" + Keys.ENTER)
    wait.until(EC.text_to_be_present_in_element((By.ID, "status"), "execute"))
    assert "eggplant_2" in browser.find_element(By.ID, "reason").text


def test_page_simulated_episode(browser, server):
    """Start a (fast, scene-env) simulated episode from the page, answer its question on the
    stream, see the execution and the finished episode."""
    pytest.importorskip("mujoco", reason="simulated episodes need the sim extra")
    from selenium.webdriver.common.by import By
    from selenium.webdriver.support import expected_conditions as EC
    from selenium.webdriver.support.ui import Select, WebDriverWait
    wait = WebDriverWait(browser, 90)
    browser.get(server.url + "/")
    wait.until(lambda d: d.execute_script("return document.body.dataset.ready") == "1")
    assert browser.find_element(By.ID, "sim-box").is_displayed()
    Select(browser.find_element(By.ID, "sim-env")).select_by_value("scene")
    browser.find_element(By.ID, "sim-btn").click()
    wait.until(EC.element_to_be_clickable((By.CSS_SELECTOR, "#sim-options .sim-option")))
    assert browser.find_element(By.ID, "sim-question").text.startswith("Which eggplant")
    browser.find_element(By.CSS_SELECTOR, "#sim-options .sim-option").click()
    wait.until(EC.text_to_be_present_in_element((By.ID, "sim-status"), "finished"))
    types = [li.get_attribute("data-type") for li in browser.find_elements(By.CSS_SELECTOR, "#sim-events li")]
    assert "answer" in types and "execution" in types and types[-1] == "end"
    # the last grounding's top hypotheses, as for a session
    assert "execute" in browser.find_element(By.ID, "primitives").text
    assert len(browser.find_elements(By.CSS_SELECTOR, "#primitives table tr")) >= 2
    wait.until(lambda d: d.execute_script(
        "const i = document.querySelector('#views img'); return !!i && i.complete && i.naturalWidth > 0"))


def _fake_bin(d: Path, name: str, body: str) -> None:
    p = d / name
    p.write_text("#!/bin/sh\n" + body + "\n")
    p.chmod(0o755)


def test_ensure_chromium_installs_with_apt_get_when_missing(tmp_path, monkeypatch):
    """The setup path CI does not take on a machine that has Chromium: a fake apt-get on an
    otherwise empty PATH 'installs' the two binaries; a failing one makes the test skip
    with apt-get's message; without root it skips saying how to install."""
    bindir, tools = tmp_path / "bin", tmp_path / "tools"
    bindir.mkdir()
    tools.mkdir()
    log = tmp_path / "apt.log"
    cp, chmod = shutil.which("cp"), shutil.which("chmod")
    _fake_bin(tools, "apt-get", f'echo "$@" >> {log}\n'
                                f'[ "$1" = install ] && {{ printf "#!/bin/sh\\n" > {bindir}/chromium; '
                                f'{cp} {bindir}/chromium {bindir}/chromedriver; {chmod} +x {bindir}/*; }}\nexit 0')
    monkeypatch.setenv("PATH", f"{bindir}:{tools}")
    monkeypatch.setattr(os, "geteuid", lambda: 0)
    assert ensure_chromium() == (str(bindir / "chromium"), str(bindir / "chromedriver"))
    calls = log.read_text().splitlines()
    assert calls[0].startswith("update") and calls[1].startswith("install") and "chromium-driver" in calls[1]
    for f in bindir.iterdir():
        f.unlink()
    _fake_bin(tools, "apt-get", 'echo "E: Unable to locate package chromium" >&2; exit 100')
    with pytest.raises(pytest.skip.Exception, match="Unable to locate package chromium"):
        ensure_chromium()
    monkeypatch.setattr(os, "geteuid", lambda: 1000)
    with pytest.raises(pytest.skip.Exception, match="cannot install it"):
        ensure_chromium()


def test_api_docs_render_offline(browser, server):
    """/docs draws every route from the packaged Swagger UI assets (no CDN)."""
    pytest.importorskip("swagger_ui_bundle", reason="swagger-ui-bundle-v2 (serve extra) is not installed")
    from selenium.webdriver.support.ui import WebDriverWait
    browser.get(server.url + "/docs")
    WebDriverWait(browser, 30).until(
        lambda d: d.execute_script("return document.querySelectorAll('.opblock').length") >= 10)
    srcs = browser.execute_script("return [...document.scripts].map(s => s.src).filter(Boolean)")
    assert srcs and all(s.startswith(server.url) for s in srcs)


def test_page_answers_a_session_a_robot_started(browser, server):
    """The robot (this test, through the client) opens a session; the page attaches to it
    from the open-sessions list, the person clicks an option, the robot sees execute, acts,
    pushes its next observation, and the page follows."""
    import copy
    import json
    from selenium.webdriver.common.by import By
    from selenium.webdriver.support import expected_conditions as EC
    from selenium.webdriver.support.ui import Select, WebDriverWait
    from refguard.client import Client
    scene = json.loads((ROOT / "examples" / "scenes" / "eggplants_frames.json").read_text())
    robot = Client(server.url)
    session = robot.session(scene, "pick the eggplant left of the can and put it in the bowl")
    assert session.status == "clarify"
    wait = WebDriverWait(browser, 30)
    browser.get(server.url + "/")
    wait.until(lambda d: d.execute_script("return document.body.dataset.ready") == "1")
    wait.until(lambda d: any(o.get_attribute("value") == session.id
                             for o in d.find_elements(By.CSS_SELECTOR, "#session-select option")))
    Select(browser.find_element(By.ID, "session-select")).select_by_value(session.id)
    browser.find_element(By.ID, "attach-btn").click()
    wait.until(EC.text_to_be_present_in_element((By.ID, "status"), "clarify"))
    assert browser.find_element(By.ID, "instruction").get_attribute("value").startswith("pick the eggplant")
    browser.find_elements(By.CSS_SELECTOR, "#options .option-btn")[0].click()
    wait.until(EC.text_to_be_present_in_element((By.ID, "status"), "execute"))
    session.refresh()
    assert session.status == "execute" and session.cleared[0]["target"] == "eggplant_1"
    session.push_scene(dict(copy.deepcopy(scene), held="eggplant_1"), executed=1)  # the robot picked
    wait.until(lambda d: len(d.find_elements(By.CSS_SELECTOR, "#history li")) == 3)  # create, answer, scene
    assert "place 2 of 2" in browser.find_element(By.ID, "reason").text
    session.push_scene(scene, executed=1)
    wait.until(EC.text_to_be_present_in_element((By.ID, "status"), "done"))
    session.close()
