"""What a face costs a controller, side by side in one run of this script:
the built-in rowguide in-process (C), a Python controller in-process
(rowsim.run(controller=...)) and the same Python over the co-simulation
protocol from a child process (exec:), each as a controller that does
nothing (the transport's own cost) and as rowguide's Python reference.

    PYTHONPATH=build/python python3 tests/python/bench_face_overhead.py [--repeats 5]

A face's round trip is summary.json's controller.timing.round_trip_mean_us
(the scan handed over to the command back); best of the repeats.
"""

import argparse
import os
import sys
import tempfile
import textwrap

import rowsim

CLIENTS = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "controller",
                       "clients", "python")

# A protocol controller that answers 0 V at once: the exec: transport's own cost.
IDLE_CLIENT = textwrap.dedent("""\
    import sys
    sys.path.insert(0, %r)
    import cosim_protocol as protocol
    read, out = sys.stdin.buffer, sys.stdout.buffer
    def write(data):
        out.write(data)
        out.flush()
    message_type, payload = protocol.read_frame(read)
    write(protocol.welcome("idle"))
    answered = 0
    while True:
        message_type, payload = protocol.read_frame(read)
        if message_type == protocol.GOODBYE:
            write(protocol.goodbye(answered))
            break
        scan = protocol.Scan(payload)
        write(protocol.command(scan.sequence, 0.0, 0.0, False))
        answered += 1
    """)


class Idle:
    def step(self, scan):
        return 0.0


def round_trip_us(scenario, controller, repeats):
    best = None
    for _ in range(repeats):
        result = rowsim.run(scenario, seed=1, controller=controller, threads=1)
        timing = result.summary["controller"]["timing"]
        best = timing["round_trip_mean_us"] if best is None else min(
            best, timing["round_trip_mean_us"])
    return best, timing["faces"]


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--repeats", type=int, default=5)
    arguments = parser.parse_args()
    scenario = rowsim.Scenario.default()
    with tempfile.TemporaryDirectory() as folder:
        idle_client = os.path.join(folder, "idle_client.py")
        with open(idle_client, "w") as f:
            f.write(IDLE_CLIENT % os.path.abspath(CLIENTS))
        reference_client = os.path.join(CLIENTS, "rowguide_client.py")
        cases = [
            ("built-in rowguide (C), in-process", None),
            ("Python, does nothing, in-process", Idle()),
            ("Python, does nothing, exec:", "exec:%s %s" % (sys.executable, idle_client)),
            ("Python reference rowguide, in-process", rowsim.ReferenceController()),
            ("Python reference rowguide, exec:", "exec:%s %s" % (sys.executable,
                                                                reference_client)),
        ]
        print("| controller | round trip a face [us], best of %d | faces |" % arguments.repeats)
        print("| --- | --- | --- |")
        for name, controller in cases:
            us, faces = round_trip_us(scenario, controller, arguments.repeats)
            print("| %s | %.1f | %d |" % (name, us, faces))


if __name__ == "__main__":
    main()
