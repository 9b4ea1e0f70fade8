"""`step` releases the GIL: another Python thread runs while the rover is stepped."""

import threading
import time

import coresim
from conftest import FLAT


def test_another_thread_runs_while_stepping():
    sim = coresim.Sim.load(FLAT)
    stop = threading.Event()
    count = [0]

    def counter():
        while not stop.is_set():
            count[0] += 1

    t = threading.Thread(target=counter)
    t.start()
    time.sleep(0.02)
    before = count[0]
    sim.step(20000)
    during = count[0] - before
    stop.set()
    t.join()
    assert sim.tick == 20000
    # Were the GIL held through the step, the counter could not move until it returned.
    assert during > 10_000
