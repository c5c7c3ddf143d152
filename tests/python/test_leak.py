"""2,000 episodes in one process keep resident memory flat (within 10%)."""
import vomcts
from conftest import PAPER


def rss_kib():
    with open("/proc/self/status") as f:
        for line in f:
            if line.startswith("VmRSS:"):
                return int(line.split()[1])
    raise AssertionError("no VmRSS")


def episodes(env, planner, n):
    for i in range(n):
        obs, _ = env.reset(seed=i)
        for _ in range(2):
            obs, _, term, trunc, _ = env.step(planner.plan(obs))
            if term or trunc:
                break
        if i % 20 == 0:  # the record's conversion too, at a twentieth of the cost
            env.record()


def test_rss_flat_over_2000_episodes():
    env = vomcts.Env(PAPER)
    planner = vomcts.make_planner("vo_planner")
    episodes(env, planner, 200)  # warm-up: allocator pools, caches
    before = rss_kib()
    episodes(env, planner, 2000)
    after = rss_kib()
    assert after <= before * 1.10, (before, after)
