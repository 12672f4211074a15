"""The Python participant client (python/fsi_participant): its call-order errors and deadlines
offline, and through `fsi run` against the stand-in fluid fsi_test_participant: a run to the end
time, a solver computing for longer than the liveness timeout (only the background heartbeats
keep it in the run), an abort with a reason, a call out of order. Environment (set by ctest):
FSI_BIN_DIR, PYTHONPATH with the assembled package."""
import json
import os
import shutil
import subprocess
import tempfile
import threading
import time
import unittest

import zmq

from fsi_participant import (CallOrderError, CouplingError, FluidPoints, Kinematics,
                             Participant)
from fsi_participant import wire
from fsi_participant.wire import pb

BIN = os.environ.get("FSI_BIN_DIR", "")
SOLID = os.path.join(os.path.dirname(os.path.abspath(__file__)), "tools", "python_solid.py")


class Offline(unittest.TestCase):
    def test_calls_before_connect_name_the_call(self):
        p = Participant()
        for call, name in ((lambda: p.propose(1e-3, "x"), "propose()"),
                           (p.wait_grant, "wait_grant()"), (p.receive_loads, "receive_loads()"),
                           (lambda: p.send_kinematics(Kinematics()), "send_kinematics()"),
                           (lambda: p.finish("{}"), "finish()")):
            with self.assertRaises(CallOrderError) as caught:
                call()
            self.assertIn(name + " called before connect()", str(caught.exception))
        p.abort("never connected")  # never raises, in any state
        p.close()

    def test_no_token_is_refused_naming_the_variable(self):
        saved = os.environ.pop("FSI_RUN_TOKEN", None)
        try:
            with self.assertRaises(CouplingError) as caught:
                Participant().connect("ipc:///nonexistent/broker.sock", "solid", "t")
            self.assertIn("FSI_RUN_TOKEN", str(caught.exception))
        finally:
            if saved is not None:
                os.environ["FSI_RUN_TOKEN"] = saved

    def test_a_missing_broker_ends_at_the_registration_deadline(self):
        folder = tempfile.mkdtemp()
        p = Participant()
        start = time.monotonic()
        with self.assertRaises(CouplingError) as caught:
            p.connect(f"ipc://{folder}/nobody.sock", "solid", "t", token="x", deadline=0.5)
        elapsed = time.monotonic() - start
        self.assertIn("the registration reply", str(caught.exception))
        self.assertGreaterEqual(elapsed, 0.5)
        self.assertLess(elapsed, 2.0)  # a deadline, not a hang
        p.close()
        shutil.rmtree(folder)

    def test_declared_fluid_points_reach_the_message_and_are_checked(self):
        k = Kinematics(ids=[1], positions=[0.0, 0.0], velocities=[0.0, 0.0], volumes=[1.0],
                       fluid_points=FluidPoints(ids=[5, 6], positions=[0.0, 1.0, 2.0, 3.0],
                                                volumes=[0.5, 0.5]))
        message = wire.kinematics_to_proto(k)
        self.assertTrue(message.HasField("fluid_points"))
        self.assertEqual(list(message.fluid_points.ids), [5, 6])
        self.assertIsNone(wire.check_kinematics(message))
        self.assertFalse(wire.kinematics_to_proto(Kinematics()).HasField("fluid_points"))
        k.fluid_points.volumes = [0.5]
        self.assertIn("fluid_points.volumes has 1 values",
                      wire.check_kinematics(wire.kinematics_to_proto(k)))

    def test_a_bad_role_is_a_value_error(self):
        with self.assertRaises(ValueError):
            Participant().connect("ipc:///x", "beam", "t", token="x")


class Curve(unittest.TestCase):
    """With FSI_CURVE_SERVER_KEY set the client encrypts (the shared contract with fsi): a CURVE
    ROUTER standing in for the broker receives its registration only if the handshake with the
    given keys succeeded."""

    def setUp(self):
        self.saved = {k: os.environ.get(k) for k in
                      ("FSI_CURVE_SERVER_KEY", "FSI_CURVE_PUBLIC_KEY", "FSI_CURVE_SECRET_KEY")}
        self.server_public, self.server_secret = zmq.curve_keypair()
        client_public, client_secret = zmq.curve_keypair()
        os.environ["FSI_CURVE_PUBLIC_KEY"] = client_public.decode()
        os.environ["FSI_CURVE_SECRET_KEY"] = client_secret.decode()
        self.context = zmq.Context()
        self.router = self.context.socket(zmq.ROUTER)
        self.router.curve_server = True
        self.router.curve_secretkey = self.server_secret
        self.router.setsockopt(zmq.LINGER, 0)
        port = self.router.bind_to_random_port("tcp://127.0.0.1")
        self.endpoint = f"tcp://127.0.0.1:{port}"

    def tearDown(self):
        self.router.close()
        self.context.term()
        for k, v in self.saved.items():
            if v is None:
                os.environ.pop(k, None)
            else:
                os.environ[k] = v

    def answer_one_registration(self, received, wait_ms=3000):
        if self.router.poll(wait_ms):
            identity, data = self.router.recv_multipart()
            hello = pb.Envelope()
            hello.ParseFromString(data)
            received.append(hello.registration.token)
            reply = pb.Envelope(protocol_version=pb.PROTOCOL_VERSION_CURRENT, sender="broker",
                                registration_reply=pb.RegistrationReply(
                                    accepted=True, parameters=pb.RunParameters(run_id="curve")))
            self.router.send_multipart([identity, reply.SerializeToString()])

    def test_registers_over_an_encrypted_socket(self):
        os.environ["FSI_CURVE_SERVER_KEY"] = self.server_public.decode()
        received = []
        broker = threading.Thread(target=self.answer_one_registration, args=(received,))
        broker.start()
        p = Participant()
        run = p.connect(self.endpoint, "solid", "curve_test", token="secret", deadline=3.0)
        broker.join()
        self.assertEqual(received, ["secret"])
        self.assertEqual(run.run_id, "curve")
        p.abort("test over")
        p.close()

    def test_a_wrong_server_key_gets_no_registration_through(self):
        os.environ["FSI_CURVE_SERVER_KEY"] = zmq.curve_keypair()[0].decode()
        received = []
        broker = threading.Thread(target=self.answer_one_registration, args=(received, 1000))
        broker.start()
        p = Participant()
        with self.assertRaises(CouplingError) as caught:
            p.connect(self.endpoint, "solid", "curve_test", token="secret", deadline=0.5)
        self.assertIn("the registration reply", str(caught.exception))
        p.close()
        broker.join()
        self.assertEqual(received, [])

    def test_a_server_key_without_the_key_pair_is_refused(self):
        os.environ["FSI_CURVE_SERVER_KEY"] = self.server_public.decode()
        del os.environ["FSI_CURVE_SECRET_KEY"]
        with self.assertRaises(CouplingError) as caught:
            Participant().connect(self.endpoint, "solid", "curve_test", token="secret")
        self.assertIn("FSI_CURVE_SECRET_KEY", str(caught.exception))


@unittest.skipUnless(BIN, "FSI_BIN_DIR not set (run through ctest)")
class ThroughFsi(unittest.TestCase):
    def setUp(self):
        self.dir = tempfile.mkdtemp(prefix="fsi_python_participant_")

    def tearDown(self):
        shutil.rmtree(self.dir, ignore_errors=True)

    def run_fsi(self, solid_flags, coupling="{scheme: subcycled}", end=0.02):
        scene = os.path.join(self.dir, "scene.yaml")
        with open(scene, "w") as f:
            f.write(f"scene: python_client\ndimension: 2\ntime: {{end: {end}, output_interval: "
                    f"{end}}}\nfluids: [{{name: water}}]\nsolids: [{{name: plate}}]\n"
                    f"coupling: {coupling}\n")
        out = os.path.join(self.dir, "out")
        fluid = f"{BIN}/fsi_test_participant --role fluid --dt 1e-3"
        solid = f"/usr/bin/python3 {SOLID} {solid_flags}"
        result = subprocess.run(
            [f"{BIN}/fsi", "run", scene, "--out", out, "--quiet", "--no-plots", "--overwrite",
             "--fluid-cmd", fluid, "--solid-cmd", solid],
            stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True, timeout=60)
        with open(os.path.join(out, "summary.json")) as f:
            return result, json.load(f), out

    def test_runs_to_the_end_time_with_and_without_piggybacking(self):
        for piggyback in ("true", "false"):
            result, summary, _ = self.run_fsi("", f"{{scheme: subcycled, piggyback: {piggyback}}}")
            self.assertEqual(result.returncode, 0, result.stdout)
            solid = summary["participants"]["solid"]["summary"]
            self.assertEqual(solid["solver"], "python_solid")
            self.assertEqual(solid["windows"], 20)  # 0.02 s in the fluid's 1e-3 s windows
            self.assertAlmostEqual(solid["end_time"], 0.02, places=12)

    def test_a_version_1_client_still_couples_under_the_explicit_schemes(self):
        # Version 2 only added implicit coupling's fields (docs/protocol.md): a version-1 peer
        # couples under lockstep and subcycled, and is refused, saying why, under implicit.
        for scheme in ("lockstep", "subcycled"):
            result, summary, _ = self.run_fsi("--protocol-version 1", f"{{scheme: {scheme}}}")
            self.assertEqual(result.returncode, 0, result.stdout)
            self.assertEqual(summary["participants"]["solid"]["summary"]["windows"], 20)
        result, summary, _ = self.run_fsi("--protocol-version 1", "{scheme: implicit}")
        self.assertNotEqual(result.returncode, 0)
        self.assertIn("implicit needs protocol version 2", result.stdout + json.dumps(summary))

    def test_an_implicit_run_redoes_windows_and_accepts_the_last(self):
        # Implicit coupling through the Python client: each window evaluated three times by the
        # scripted solid (it checks that the loads answer each redo's positions and echo its
        # iteration), the final window accepted with converged kinematics.
        result, summary, _ = self.run_fsi("--mode implicit", "{scheme: implicit}")
        self.assertEqual(result.returncode, 0, result.stdout)
        solid = summary["participants"]["solid"]["summary"]
        self.assertEqual(solid["windows"], 20)
        self.assertEqual(solid["evaluations"], 60)
        fluid = summary["participants"]["fluid"]["summary"]
        self.assertEqual(fluid["windows"], 20)
        self.assertEqual(fluid["redone_evaluations"], 40)  # two redos in each of 20 windows
        self.assertAlmostEqual(solid["end_time"], 0.02, places=12)

    def test_heartbeats_keep_a_long_computation_alive(self):
        # Sleeping 1.5 s against a 0.6 s liveness timeout: without the background thread's
        # heartbeats the broker would end the run ("silent").
        result, summary, _ = self.run_fsi(
            "--mode slow --sleep 1.5",
            "{scheme: subcycled, heartbeat_interval: 0.1, liveness_timeout: 0.6}")
        self.assertEqual(result.returncode, 0, result.stdout)
        self.assertEqual(summary["status"], "completed")

    def test_abort_reaches_the_summary_with_its_reason(self):
        result, summary, _ = self.run_fsi("--mode abort --reason 'the beam diverged (test)'")
        self.assertNotEqual(result.returncode, 0)
        self.assertEqual(summary["status"], "aborted")
        self.assertIn("the beam diverged (test)", json.dumps(summary))

    def test_a_call_out_of_order_is_reported(self):
        result, summary, _ = self.run_fsi("--mode misorder")
        self.assertNotEqual(result.returncode, 0)
        self.assertIn("receive_loads() for window 0 before send_kinematics()", json.dumps(summary))


if __name__ == "__main__":
    unittest.main()
