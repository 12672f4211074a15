#!/usr/bin/python3
"""A scripted solid on the Python client, for tests/external/test_python_participant.py: one
point that never moves, checks the fake fluid's (fsi_test_participant) forces, and does what
--mode says: complete; `implicit` evaluates every window three times (iterations 0, 1, 2, each
with the point moved, checking that the fluid's loads answer that iteration's positions) and
accepts the final window with converged kinematics; `slow` computes (sleeps) --sleep wall s inside window 2 without calling
the client, so only its background heartbeats keep it alive; `abort` aborts in window 3 with
--reason; `misorder` calls receive_loads() before send_kinematics() and reports the error.
--protocol-version 1 speaks the older protocol version."""
import argparse
import sys
import time

from fsi_participant import CallOrderError, CouplingError, Kinematics, Participant
from fsi_participant.wire import pb

parser = argparse.ArgumentParser()
parser.add_argument("--coupling", default="")
parser.add_argument("--mode", default="complete", choices=["complete", "implicit", "slow", "abort", "misorder"])
parser.add_argument("--sleep", type=float, default=0.0)
parser.add_argument("--reason", default="")
parser.add_argument("--protocol-version", type=int, default=pb.PROTOCOL_VERSION_CURRENT)
args, _ = parser.parse_known_args()
if "--check" in sys.argv:
    sys.exit(0)

p = Participant(protocol_version=args.protocol_version)
try:
    p.connect(args.coupling, "solid", "python_solid")
    if args.mode == "misorder":
        try:
            p.receive_loads()
        except CallOrderError as e:
            p.abort(f"call-order error: {e}")
            sys.exit(3)
    def check(loads, positions, iteration):
        # fsi_test_participant's fluid answers -position (pressure) and 0.5 position (viscous).
        if list(loads.ids) != [7] or loads.iteration != iteration or \
                list(loads.pressure_forces) != [-x for x in positions] or \
                list(loads.viscous_forces) != [0.5 * x for x in positions]:
            raise CouplingError(f"unexpected loads {loads} for {positions}, iteration {iteration}")

    windows = 0
    evaluations = 0
    while True:
        p.propose(1e-3, "test")
        p.send_kinematics(Kinematics(ids=[7], positions=[0.5, 0.25], velocities=[0.0, 0.0],
                                     volumes=[1e-4]))
        loads = p.receive_loads()
        grant = p.wait_grant()
        check(loads, [0.5, 0.25], 0)
        evaluations += 1
        if args.mode == "implicit":
            for iteration in (1, 2):  # the redos of the window, the point moved each time
                positions = [0.5 + 0.125 * iteration, 0.25]
                p.send_kinematics(Kinematics(ids=[7], positions=positions, iteration=iteration,
                                             velocities=[0.0, 0.0], volumes=[1e-4]))
                check(p.receive_loads(), positions, iteration)
                evaluations += 1
            if grant.is_final:
                p.send_kinematics(Kinematics(iteration=3, converged=True))
        windows += 1
        if args.mode == "slow" and windows == 2:
            time.sleep(args.sleep)
        if args.mode == "abort" and windows == 3:
            p.abort(args.reason)
            sys.exit(1)
        if grant.is_final:
            break
    p.finish({"solver": "python_solid", "windows": windows, "evaluations": evaluations,
              "end_time": grant.end,
              "messages_sent": p.stats.messages_sent})
except CouplingError as e:
    print(f"python_solid: {e}", file=sys.stderr)
    p.abort(str(e))
    sys.exit(1)
finally:
    p.close()
