"""The browser replay viewer (docs/viewer.md) in a real headless Chromium.

Pages come from `vomcts view` of records made by `vomcts run` here; what a
page draws is checked against the records themselves (positions, kinds, the
first difference of two episodes), read with Python's json, not the page's.
Chromium, chromium-driver and python3-selenium are Debian packages that
scripts/setup.sh installs: a missing one is a failure, never a skip.
"""
import json
import math
import os
import shutil
import struct
import subprocess
import time
from pathlib import Path

import pytest
from selenium import webdriver
from selenium.webdriver.chrome.service import Service
from selenium.webdriver.common.action_chains import ActionChains
from selenium.webdriver.common.by import By
from selenium.webdriver.common.keys import Keys
from selenium.webdriver.support.ui import WebDriverWait

SOURCE = Path(__file__).resolve().parents[2]
VOMCTS = os.environ.get("VOMCTS_BINARY", str(SOURCE / "build" / "tools" / "vomcts"))
MIXED = SOURCE / "tests" / "viewer" / "mixed.yaml"

# The documented colours of obstacles by behaviour type (docs/viewer.md).
KIND_RGB = {
    "intention": (0, 0, 0),
    "intention_text": (85, 85, 85),
    "static": (150, 150, 150),
    "linear": (0, 150, 136),
    "trefoil": (156, 39, 176),
    "waypoints": (121, 85, 72),
    "playback": (233, 30, 99),
    "orca": (255, 152, 0),
    "social_force": (130, 150, 0),
    "recorded": (0, 172, 212),
}


def run(*args, check=True):
    result = subprocess.run([VOMCTS, *map(str, args)], capture_output=True, text=True, timeout=300)
    if check and result.returncode != 0:
        raise AssertionError(f"vomcts {' '.join(map(str, args))} failed: {result.stderr}")
    return result


@pytest.fixture(scope="module")
def records(tmp_path_factory):
    """Two planners on one scenario and seed, and a collision episode."""
    out = tmp_path_factory.mktemp("records")
    made = {}
    for name, planner, settings in [
        ("tree", "mcts_vo_tree", ["--set", "simulations=30"]),
        ("greedy", "vo_planner", []),
        ("straight", "straight", []),
    ]:
        path = out / f"{name}.json"
        run("run", MIXED, "--planner", planner, *settings, "--seed", 3, "--out", path)
        made[name] = path
    return made


@pytest.fixture(scope="module")
def browser():
    for tool in ("chromium", "chromedriver"):
        assert shutil.which(tool), f"{tool} is not installed: run scripts/setup.sh"
    options = webdriver.ChromeOptions()
    options.binary_location = shutil.which("chromium")
    for arg in ("--headless=new", "--no-sandbox", "--disable-gpu", "--disable-dev-shm-usage",
                "--force-device-scale-factor=1", "--window-size=1500,1300", "--allow-file-access-from-files"):
        options.add_argument(arg)
    options.set_capability("goog:loggingPrefs", {"browser": "ALL"})
    driver = webdriver.Chrome(service=Service(shutil.which("chromedriver")), options=options)
    yield driver
    driver.quit()


def open_page(browser, page, ready="vomctsViewer"):
    browser.get(Path(page).resolve().as_uri())
    WebDriverWait(browser, 20).until(lambda d: d.execute_script(f"return !!window.{ready}"))
    errors = [e for e in browser.get_log("browser") if e["level"] == "SEVERE"]
    assert errors == [], f"console errors on {page}: {errors}"


def view(tmp_path, *recordings, name="page.html"):
    page = tmp_path / name
    run("view", *recordings, "--out", page)
    assert page.stat().st_size > 0
    return page


def load(path):
    return json.loads(Path(path).read_text())


def states(record):
    """Frame f's obstacles (0 = initial, f = after step f - 1) as {id: (x, y, r)}."""
    frames = [record["header"]["initial"]["obstacles"]] + [s["obstacles"] for s in record["steps"]]
    return [{o["id"]: (o["p"][0], o["p"][1], o["r"]) for o in f} for f in frames]


def robot_at(record, f):
    return (record["header"]["initial"]["robot"] if f == 0 else record["steps"][f - 1]["robot"])["p"]


def kinds(record):
    return {o["id"]: o["behaviour"]["type"] for o in record["header"]["scenario"]["obstacles"]}


def canvas_data(browser, index=0):
    return browser.execute_script(f"return document.querySelectorAll('canvas.scene')[{index}].toDataURL()")


def isolated(record, f, margin=0.7):
    """Ids of frame f's obstacles with nothing else (robot, obstacle, wall label) near their centre."""
    frame = states(record)[f]
    rx, ry = robot_at(record, f)
    robot_r = record["header"]["world"]["robot_radius"]
    out = []
    for i, (x, y, r) in frame.items():
        if math.hypot(x - rx, y - ry) < r + robot_r + margin + 1.0:  # the VO rings reach beyond the robot
            continue
        if any(math.hypot(x - x2, y - y2) < r + r2 + margin for j, (x2, y2, r2) in frame.items() if j != i):
            continue
        contacts = [] if f == 0 else record["steps"][f - 1]["contacts"]
        if any(c["body"] == "obstacle" and c["body_id"] == i for c in contacts):
            continue
        out.append(i)
    return out


def test_obstacle_pixels_have_their_kind_colour(browser, records, tmp_path):
    record = load(records["tree"])
    open_page(browser, view(tmp_path, records["tree"]))
    kind_of = kinds(record)
    frames = len(record["steps"]) + 1
    checked = set()
    for f in sorted({0, 1, 5, frames // 2, frames - 1}):
        browser.execute_script(f"window.vomctsViewer.setFrame({f})")
        for i in isolated(record, f):
            x, y, _ = states(record)[f][i]
            pixel = browser.execute_script(f"return window.vomctsViewer.pixel(0, {x}, {y})")
            expected = KIND_RGB[kind_of[i]]
            assert all(abs(a - b) <= 2 for a, b in zip(pixel[:3], expected)), (
                f"frame {f}, obstacle {i} ({kind_of[i]}) at ({x}, {y}): pixel {pixel}, expected {expected}")
            checked.add((f, i))
    # Several obstacles of several kinds at several frames.
    assert len({kind_of[i] for _, i in checked}) >= 4, checked
    assert len({f for f, _ in checked}) >= 3, checked


def test_slider_play_and_keys_change_the_frame(browser, records, tmp_path):
    open_page(browser, view(tmp_path, records["tree"]))
    frame = lambda: browser.execute_script("return window.vomctsViewer.frame()")
    assert frame() == 0
    first = canvas_data(browser)
    slider = browser.find_element(By.ID, "slider")
    # A click in the slider's middle (the browser's own input event) jumps to the middle frame.
    ActionChains(browser).move_to_element(slider).click().perform()
    middle = browser.execute_script("return (window.vomctsViewer.frameCount - 1) / 2")
    assert abs(frame() - middle) <= 2, (frame(), middle)
    assert canvas_data(browser) != first
    browser.find_element(By.TAG_NAME, "body").send_keys(Keys.HOME)
    assert frame() == 0
    slider.send_keys(Keys.ARROW_RIGHT)
    slider.send_keys(Keys.ARROW_RIGHT)
    assert frame() == 2
    assert browser.find_element(By.TAG_NAME, "body").get_attribute("data-frame") == "2"
    assert canvas_data(browser) != first
    assert "frame 2 /" in browser.find_element(By.ID, "step-label").text
    # The panel follows: the step decided at frame 2 is step 2.
    assert "step 2 (decided here)" in browser.find_element(By.ID, "panel").text
    browser.find_element(By.TAG_NAME, "body").send_keys(Keys.ARROW_LEFT)
    assert frame() == 1
    browser.find_element(By.ID, "play").click()
    WebDriverWait(browser, 10).until(lambda d: frame() > 1)
    browser.find_element(By.ID, "play").click()
    stopped = frame()
    time.sleep(0.5)
    assert frame() == stopped
    browser.find_element(By.TAG_NAME, "body").send_keys(" ")  # space plays again
    WebDriverWait(browser, 10).until(lambda d: frame() > stopped)
    browser.find_element(By.TAG_NAME, "body").send_keys(" ")


def frame_for(record, toggle):
    """A frame at which `toggle` has something to draw, from the record."""
    steps = record["steps"]
    for f in range(1, len(steps) + 1):
        s = steps[f] if f < len(steps) else {"stats": {}}  # the last frame decides nothing
        moving = any(o.get("v") and math.hypot(*o["v"]) > 0.01 for o in steps[f - 1]["obstacles"])
        if toggle in ("ids", "radii", "trails") and f >= 3:
            return f
        if toggle == "velocity" and moving:
            return f
        if toggle == "vo" and s["stats"].get("safe_forward"):
            return f
        if toggle == "tree" and s["stats"].get("root_actions"):
            return f
        if toggle == "contacts" and steps[f - 1]["contacts"]:
            return f
    raise AssertionError(f"no frame of the record draws {toggle}")


@pytest.mark.parametrize("toggle,episode", [
    ("ids", "tree"), ("velocity", "tree"), ("trails", "tree"), ("radii", "tree"),
    ("vo", "tree"), ("tree", "tree"), ("contacts", "straight"),
])
def test_each_toggle_changes_the_drawing(browser, records, tmp_path, toggle, episode):
    record = load(records[episode])
    open_page(browser, view(tmp_path, records[episode]))
    f = frame_for(record, toggle)
    browser.execute_script(f"window.vomctsViewer.setFrame({f})")
    before = canvas_data(browser)
    box = browser.find_element(By.ID, f"toggle-{toggle}")
    box.click()
    after = canvas_data(browser)
    assert after != before, f"toggling {toggle} at frame {f} left the drawing as it was"
    box.click()
    assert canvas_data(browser) == before


def first_difference(a, b):
    """The first frame where two records differ, from their JSON (docs/viewer.md)."""
    def state(r, f):
        robot = r["header"]["initial"]["robot"] if f == 0 else r["steps"][f - 1]["robot"]
        obstacles = r["header"]["initial"]["obstacles"] if f == 0 else r["steps"][f - 1]["obstacles"]
        return (robot["p"], robot["heading"], [(o["id"], o["p"]) for o in obstacles])
    sa, sb = a["steps"], b["steps"]
    if state(a, 0) != state(b, 0):
        return 0
    for k in range(min(len(sa), len(sb))):
        if sa[k]["action"] != sb[k]["action"]:
            return k
        if state(a, k + 1) != state(b, k + 1):
            return k + 1
    return None if len(sa) == len(sb) else min(len(sa), len(sb))


def test_compare_page_marks_the_first_difference(browser, records, tmp_path):
    a, b = load(records["tree"]), load(records["greedy"])
    expected = first_difference(a, b)
    assert expected is not None
    open_page(browser, view(tmp_path, records["tree"], records["greedy"]))
    assert len(browser.find_elements(By.CSS_SELECTOR, "canvas.scene")) == 2
    marker = browser.find_element(By.ID, "difference-marker")
    assert marker.get_attribute("data-frame") == str(expected)
    browser.find_element(By.ID, "goto-difference").click()
    assert browser.execute_script("return window.vomctsViewer.frame()") == expected
    # One timeline drives both views.
    before = [canvas_data(browser, 0), canvas_data(browser, 1)]
    browser.find_element(By.TAG_NAME, "body").send_keys(Keys.ARROW_RIGHT)
    assert [canvas_data(browser, 0), canvas_data(browser, 1)] != before
    assert canvas_data(browser, 0) != before[0] and canvas_data(browser, 1) != before[1]


def test_the_same_episode_twice_has_no_difference(records, tmp_path):
    result = run("view", records["tree"], records["tree"], "--out", tmp_path / "same.html")
    assert "identical" in result.stdout


# ---- hostile inputs: a clear error before any page is written ---------------

def write(path, text):
    Path(path).write_text(text)
    return path


def expect_refused(tmp_path, inputs, *words):
    page = tmp_path / "refused.html"
    result = run("view", *inputs, "--out", page, check=False)
    assert result.returncode != 0, result.stdout
    assert not page.exists(), "a page was written for a bad input"
    assert not list(tmp_path.glob("*.tmp*")), "a temporary file was left"
    message = result.stderr
    assert message.count("\n") == 1 and message.startswith("vomcts: error: "), message
    for w in words:
        assert w in message, f"'{w}' not in: {message}"
    return message


def test_a_truncated_record_is_refused(records, tmp_path):
    text = Path(records["tree"]).read_text()
    bad = write(tmp_path / "truncated.json", text[: len(text) // 2])
    expect_refused(tmp_path, [bad], "truncated.json", "not JSON")


@pytest.mark.parametrize("value", ["NaN", "null", "1e999", "\"x\""])
def test_a_non_finite_position_is_refused(records, tmp_path, value):
    record = load(records["tree"])
    text = json.dumps(record)
    target = json.dumps(record["steps"][4]["obstacles"][1]["p"])
    assert text.count(target) >= 1
    record_text = json.dumps(record).replace(target, f"[{value}, 1.0]", 1)
    bad = write(tmp_path / "nan.json", record_text)
    expect_refused(tmp_path, [bad], "nan.json")


def test_a_non_finite_value_is_refused_even_unverified(records, tmp_path):
    # Past the reader (whose JSON cannot hold NaN) the viewer's own check names the field.
    record = load(records["tree"])
    record["steps"][2]["obstacles"][0]["r"] = -1.0
    bad = write(tmp_path / "radius.json", json.dumps(record))
    expect_refused(tmp_path, [bad, "--no-verify"], "radius.json", "steps[2].obstacles[0].r")


def test_a_record_of_another_format_version_is_refused(records, tmp_path):
    record = load(records["tree"])
    record["header"]["version"] = "9.0.0"
    bad = write(tmp_path / "newer.json", json.dumps(record))
    expect_refused(tmp_path, [bad], "newer.json", "header.version", "9.0.0")
    record["header"]["version"] = "recorded by hand"
    bad = write(tmp_path / "odd.json", json.dumps(record))
    expect_refused(tmp_path, [bad], "odd.json", "header.version")


def test_a_tampered_record_is_refused(records, tmp_path):
    record = load(records["tree"])
    record["steps"][3]["obstacles"][0]["p"][0] += 0.5
    bad = write(tmp_path / "moved.json", json.dumps(record))
    expect_refused(tmp_path, [bad], "moved.json", "summary.hash")


def test_two_records_of_different_scenarios_are_refused(records, tmp_path):
    other = tmp_path / "other.json"
    run("run", SOURCE / "scenarios" / "static.yaml", "--planner", "straight", "--seed", 3, "--out", other)
    expect_refused(tmp_path, [records["tree"], other], "different scenarios", "other.json")
    seed4 = tmp_path / "seed4.json"
    run("run", MIXED, "--planner", "straight", "--seed", 4, "--out", seed4)
    expect_refused(tmp_path, [records["straight"], seed4], "different seeds")


def test_an_existing_page_is_kept_when_the_input_is_bad(records, tmp_path):
    page = write(tmp_path / "kept.html", "old page")
    bad = write(tmp_path / "truncated.json", "{\"header\": ")
    result = run("view", bad, "--out", page, check=False)
    assert result.returncode != 0
    assert Path(page).read_text() == "old page"


# ---- size and speed (figures printed, the size limit asserted) -------------

def fnv_words(words):
    h = 0xCBF29CE484222325
    for w in words:
        for byte in w:
            h ^= byte
            h = (h * 0x100000001B3) & 0xFFFFFFFFFFFFFFFF
    return h


def state_words(step, robot, obstacles):
    d = lambda v: struct.pack("<d", 0.0 if v == 0 else v)
    q = lambda i: struct.pack("<q", i)
    words = [q(step), d(robot[0]), d(robot[1]), q(len(obstacles))]
    for o in sorted(obstacles, key=lambda o: o["id"]):
        words += [q(o["id"]), d(o["p"][0]), d(o["p"][1])]
    return words


def big_record(template, steps, count):
    """A record of `steps` steps among `count` moving obstacles (hash recomputed, docs/record.md)."""
    r = load(template)
    r["header"]["scenario"]["obstacles"] = [
        {"id": i, "position": [1, 1], "radius": 0.1, "max_speed": 0.2, "behaviour": {"type": list(KIND_RGB)[i % 10]}}
        for i in range(count)]

    def obstacles(k):
        return [{"id": i, "p": [round(5 + 4 * math.cos(0.01 * k + i), 6), round(5 + 4 * math.sin(0.013 * k + 2 * i), 6)],
                 "r": 0.1, "vmax": 0.2, "v": [round(0.04 * math.sin(k + i), 6), round(0.04 * math.cos(k - i), 6)]}
                for i in range(count)]
    r["header"]["initial"]["obstacles"] = [{k: v for k, v in o.items() if k != "v"} for o in obstacles(0)]
    template_step = r["steps"][0]
    out = []
    for k in range(steps):
        s = json.loads(json.dumps(template_step))
        s["step"], s["time"] = k, float(k)
        s["robot"] = {"p": [1 + 0.007 * k, 1 + 0.007 * k], "heading": 0.785, "speed": 0.1}
        s["obstacles"], s["contacts"], s["removed"], s["warnings"] = obstacles(k + 1), [], [], []
        out.append(s)
    r["steps"] = out
    words = state_words(-1, r["header"]["initial"]["robot"]["p"], r["header"]["initial"]["obstacles"])
    for s in out:
        words += state_words(s["step"], s["robot"]["p"], s["obstacles"])
    summary = r["summary"]
    summary.update({"steps": steps, "hash": f"{fnv_words(words):016x}", "outcome": "timeout", "collision": None})
    return r


def test_a_1000_step_100_obstacle_page_is_small_and_fast(browser, records, tmp_path):
    path = write(tmp_path / "big.json", json.dumps(big_record(records["tree"], 1000, 100)))
    page = view(tmp_path, path, name="big.html")
    size = page.stat().st_size
    print(f"\nviewer: 1000 steps x 100 obstacles: page {size / 1e6:.2f} MB")
    assert size <= 5_000_000, f"page of {size} bytes"
    start = time.perf_counter()
    open_page(browser, page)
    timing = browser.execute_script(
        "const n = performance.getEntriesByType('navigation')[0];"
        "return {first: window.vomctsViewer.firstFrameMs, loaded: n ? n.loadEventEnd : null};")
    scrub = browser.execute_script("return window.vomctsViewer.scrub(300)")
    print(f"viewer: first frame drawn {timing['first']:.0f} ms after navigation start "
          f"(load event {timing['loaded']:.0f} ms; {1000 * (time.perf_counter() - start):.0f} ms as the driver saw it); "
          f"scrubbing {scrub:.0f} frames/s")
    browser.execute_script("window.vomctsViewer.setFrame(0); document.getElementById('speed').value = '7';"
                           "document.getElementById('speed').dispatchEvent(new Event('change'));")
    browser.find_element(By.ID, "play").click()
    t0 = browser.execute_script("return [performance.now(), window.vomctsViewer.frame()]")
    time.sleep(2.0)
    t1 = browser.execute_script("return [performance.now(), window.vomctsViewer.frame()]")
    browser.find_element(By.ID, "play").click()
    print(f"viewer: playback at 32x: {(t1[1] - t0[1]) / ((t1[0] - t0[0]) / 1000):.0f} steps/s shown")
    assert t1[1] > t0[1]


# ---- the scenario preview ----------------------------------------------------

def test_scenario_preview_plays_the_scripted_motion(browser, tmp_path):
    # The same motion as an episode whose robot stands still (the stop planner),
    # as long as that episode lasts: trefoil obstacles do not react to the robot.
    trefoil = SOURCE / "scenarios" / "trefoil.yaml"
    stood = tmp_path / "stood.json"
    run("run", trefoil, "--planner", "stop", "--seed", 1, "--out", stood)
    record = load(stood)
    page = tmp_path / "preview.html"
    result = run("view", trefoil, "--seed", 1, "--out", page)
    assert "400 steps of scripted motion" in result.stdout  # episode.max_steps of the file
    open_page(browser, page)
    assert browser.execute_script("return window.vomctsViewer.frameCount") == 401
    assert browser.find_element(By.ID, "toggle-ids").is_selected()  # ids on for authoring
    checked = 0
    for f in (0, 7, len(record["steps"])):
        browser.execute_script(f"window.vomctsViewer.setFrame({f})")
        for i in isolated(record, f):
            x, y, _ = states(record)[f][i]
            pixel = browser.execute_script(f"return window.vomctsViewer.pixel(0, {x}, {y})")
            assert all(abs(a - b) <= 2 for a, b in zip(pixel[:3], KIND_RGB["trefoil"])), (f, i, pixel)
            checked += 1
    assert checked >= 6
    assert "step" in browser.find_element(By.ID, "panel").text


def test_a_bad_scenario_is_refused_before_a_preview(tmp_path):
    bad = write(tmp_path / "bad.yaml", MIXED.read_text().replace("max_speed: 0.2, behaviour: {type: linear",
                                                                  "max_speed: fast, behaviour: {type: linear"))
    message = expect_refused(tmp_path, [bad], "bad.yaml", "max_speed")
    assert "bad.yaml:12:" in message, message  # file:line of the bad value
    expect_refused(tmp_path, [MIXED, MIXED], "previewed alone")


# ---- the sweep dashboard -----------------------------------------------------

@pytest.fixture(scope="module")
def sweep_dir(tmp_path_factory):
    out = tmp_path_factory.mktemp("sweep") / "runs"
    run("sweep", SOURCE / "tests" / "viewer" / "sweep.yaml", "--out", out, "--jobs", 2)
    return out


def rows_of(folder):
    return [json.loads(line) for line in (Path(folder) / "episodes.jsonl").read_text().splitlines() if line.strip()]


def select(browser, name, value):
    browser.execute_script(
        f"const s = document.getElementById('filter-{name}'); s.value = {json.dumps(value)};"
        "s.dispatchEvent(new Event('change'));")


def test_dashboard_filters_and_opens_episodes(browser, sweep_dir):
    result = run("report", sweep_dir, "--html")
    assert "dashboard ->" in result.stdout
    page = Path(sweep_dir) / "report.html"
    rows = rows_of(sweep_dir)
    open_page(browser, page, "vomctsDashboard")
    summary_rows = len(browser.find_elements(By.CSS_SELECTOR, "#summary tr")) - 1
    assert summary_rows == len({(r["scenario"], r["planner"]) for r in rows})
    assert len(browser.find_elements(By.CSS_SELECTOR, "#figures img")) >= 1
    count = lambda: len(browser.find_elements(By.CSS_SELECTOR, "#episodes tr.episode"))
    assert count() == len(rows)
    for planner in ("straight", "vo_planner"):
        select(browser, "planner", planner)
        assert count() == sum(r["planner"] == planner for r in rows)
    select(browser, "planner", "")
    for outcome in sorted({r["outcome"] for r in rows}):
        select(browser, "outcome", outcome)
        assert count() == sum(r["outcome"] == outcome for r in rows), outcome
    select(browser, "outcome", "collision")
    select(browser, "planner", "straight")
    expected = [r for r in rows if r["outcome"] == "collision" and r["planner"] == "straight"]
    assert count() == len(expected) > 0
    # Opening a row shows that episode, and its replay page once `vomcts view` made it.
    browser.find_elements(By.CSS_SELECTOR, "#episodes tr.episode")[0].click()
    detail = browser.find_element(By.ID, "episode-detail")
    key = detail.get_attribute("data-key")
    row = next(r for r in rows if r["key"] == key)
    assert row in expected
    assert row["hash"] in detail.text
    link = browser.find_element(By.ID, "episode-replay").get_attribute("href")
    record = Path(sweep_dir) / row["record"]
    run("view", record, "--out", record.with_suffix(".html"))
    browser.get(link)
    WebDriverWait(browser, 20).until(lambda d: d.execute_script("return !!window.vomctsViewer"))
    assert browser.execute_script("return window.vomctsViewer.frameCount") == row["steps"] + 1


def test_dashboard_of_4340_episodes_stays_fast(browser, sweep_dir, tmp_path):
    # The crowd sweep's size: the small sweep's rows again under other seeds.
    big = tmp_path / "big"
    big.mkdir()
    shutil.copy(Path(sweep_dir) / "sweep.json", big / "sweep.json")
    rows = rows_of(sweep_dir)
    with open(big / "episodes.jsonl", "w") as out:
        for n in range(4340):
            r = dict(rows[n % len(rows)])
            r["seed"] = n
            r["key"] = r["key"].rsplit("/", 1)[0] + f"/{n}"
            r.pop("record", None)
            out.write(json.dumps(r) + "\n")
    run("report", big, "--html", "--no-figures")
    page = big / "report.html"
    open_page(browser, page, "vomctsDashboard")
    ready = browser.execute_script("return window.vomctsDashboard.readyMs")
    filter_ms = browser.execute_script(
        "const t = performance.now(); const s = document.getElementById('filter-planner');"
        "s.value = 'stop'; s.dispatchEvent(new Event('change')); return performance.now() - t;")
    matching = browser.execute_script("return window.vomctsDashboard.matching()")
    assert matching == sum(1 for n in range(4340) if rows[n % len(rows)]["planner"] == "stop")
    print(f"\ndashboard: 4340 episodes, page {page.stat().st_size / 1e6:.2f} MB, ready {ready:.0f} ms after "
          f"navigation start, a filter redraws in {filter_ms:.0f} ms")


def test_compare_html_links_each_discordant_seed_to_its_pair(browser, sweep_dir):
    run("compare", sweep_dir, "--baseline", "stop", "--against", "straight", "--html")
    rows = rows_of(sweep_dir)
    outcome = {(r["planner"], r["seed"]): r for r in rows}
    discordant = sorted(s for (p, s), r in outcome.items()
                        if p == "stop" and outcome[("straight", s)]["outcome"] != r["outcome"])
    assert discordant
    browser.get((Path(sweep_dir) / "compare.html").resolve().as_uri())
    links = browser.find_elements(By.CSS_SELECTOR, "#seeds a")
    assert [int(a.text.split("seed ")[1].split(":")[0]) for a in links] == discordant
    seed = discordant[-1]
    link = next(a for a in links if f"seed {seed}:" in a.text).get_attribute("href")
    expected = first_difference(load(Path(sweep_dir) / outcome[("stop", seed)]["record"]),
                                load(Path(sweep_dir) / outcome[("straight", seed)]["record"]))
    browser.get(link)
    WebDriverWait(browser, 20).until(lambda d: d.execute_script("return !!window.vomctsViewer"))
    assert [e for e in browser.get_log("browser") if e["level"] == "SEVERE"] == []
    assert browser.find_element(By.ID, "difference-marker").get_attribute("data-frame") == str(expected)
