"""Whether a call releases the GIL: a Python thread ticks every 5 ms while it runs. With the GIL
held the ticker stalls for the whole call; released, it ticks on."""
import threading
import time


def ticks_during(call):
    """Runs call() and returns (ticks while it ran, its duration [s])."""
    ticks, done = [], threading.Event()

    def ticker():
        while not done.is_set():
            ticks.append(time.perf_counter())
            time.sleep(0.005)

    t = threading.Thread(target=ticker)
    t.start()
    try:
        start = time.perf_counter()
        call()
        elapsed = time.perf_counter() - start
    finally:
        done.set()
        t.join()
    return len([x for x in ticks if start <= x <= start + elapsed]), elapsed


def assert_gil_released(call):
    """call() ticks the ticker at least 30 % of the time it would tick alone."""
    n, elapsed = ticks_during(call)
    assert elapsed > 0.05
    assert n >= 0.3 * elapsed / 0.005, (n, elapsed)
