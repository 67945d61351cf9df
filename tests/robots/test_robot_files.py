#!/usr/bin/python3
"""The shipped robot files against independent truth (no opspace code involved).

UR5e (robots/ur5e/): tool0 of the URDF against UR's published standard-DH forward kinematics,
the centres of mass and inertia tensors against UR's DH-frame values and ur_description's
tensors, the named singular poses against det J of the URDF's own geometric Jacobian and
the closed form det J = a2 a3 s3 s5 (a2 c2 + a3 c23 + d5 s234).
PUMA 560 (robots/puma560/): scripts/robot_urdf.py --check (the committed URDF and sidecar are
what the YAML generates), and the URDF's frames against the YAML's modified-DH table.

  test_robot_files.py [-v] [Class[.method]]   (Debian's /usr/bin/python3: numpy, yaml)
"""

import math
import os
import shutil
import subprocess
import sys
import tempfile
import unittest
import xml.etree.ElementTree as ET

import numpy as np
import yaml

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
UR5E = os.path.join(ROOT, "robots", "ur5e", "ur5e.urdf")
UR5E_SIDECAR = os.path.join(ROOT, "robots", "ur5e", "ur5e.sidecar.yaml")
PUMA_YAML = os.path.join(ROOT, "robots", "puma560", "puma560.yaml")
PUMA_URDF = os.path.join(ROOT, "robots", "puma560", "puma560.urdf")
GENERATOR = os.path.join(ROOT, "scripts", "robot_urdf.py")

# UR's page "DH Parameters for calculations of kinematics and dynamics" (UR5e), standard DH.
UR_D = [0.1625, 0.0, 0.0, 0.1333, 0.0997, 0.0996]
UR_A = [0.0, -0.425, -0.3922, 0.0, 0.0, 0.0]
UR_ALPHA = [math.pi / 2, 0.0, 0.0, math.pi / 2, -math.pi / 2, 0.0]
UR_MASS = [3.761, 8.058, 2.846, 1.37, 1.3, 0.365]
UR_COM = [[0, -0.02561, 0.00193], [0.2125, 0, 0.11336], [0.15, 0, 0.0265],
          [0, -0.0018, 0.01634], [0, 0.0018, 0.01634], [0, 0, -0.001159]]
# ur_description config/ur5e/physical_parameters.yaml: ixx ixy ixz iyy iyz izz in DH frame {i}.
UR_TENSOR = [[0.00700210, 0.00000073, -0.00001053, 0.00648091, 0.00049994, 0.00657286],
             [0.01505885, -0.00005400, 0.00000563, 0.33388086, -0.00000181, 0.33247207],
             [0.00399632, -0.00001365, 0.00137272, 0.07879254, -0.00000660, 0.07848510],
             [0.00165491, -0.00000282, -0.00000438, 0.00135962, 0.00010157, 0.00126279],
             [0.00135617, -0.00000274, 0.00000444, 0.00127827, -0.00005048, 0.00096614],
             [0.00018694, 0.00000006, -0.00000017, 0.00018908, -0.00000092, 0.00025756]]
UR_TORQUE = [150, 150, 150, 28, 28, 28]
# ur_description config/ur5e/default_kinematics.yaml: joint origins x y z roll pitch yaw (on
# base_link_inertia, UR's base frame), and physical_parameters.yaml's center_of_mass (link frames).
UR_KIN = [[0, 0, 0.1625, 0, 0, 0], [0, 0, 0, 1.570796327, 0, 0], [-0.425, 0, 0, 0, 0, 0],
          [-0.3922, 0, 0.1333, 0, 0, 0], [0, -0.0997, -2.044881182297852e-11, 1.570796327, 0, 0],
          [0, 0.09959999999999999, -2.042830148012698e-11, 1.570796326589793, 3.141592653589793,
           3.141592653589793]]
UR_COG = [[0, -0.00193, -0.02561], [-0.2125, 0, 0.11336], [-0.2422, 0, 0.0265],
          [0, -0.01634, -0.0018], [0, 0.01634, -0.0018], [0, 0, -0.001159]]


def rot_x(a):
    c, s = math.cos(a), math.sin(a)
    return np.array([[1, 0, 0], [0, c, -s], [0, s, c]])


def rot_z(a):
    c, s = math.cos(a), math.sin(a)
    return np.array([[c, -s, 0], [s, c, 0], [0, 0, 1]])


def rot_y(a):
    c, s = math.cos(a), math.sin(a)
    return np.array([[c, 0, s], [0, 1, 0], [-s, 0, c]])


def homogeneous(R=None, p=None):
    T = np.eye(4)
    if R is not None:
        T[:3, :3] = R
    if p is not None:
        T[:3, 3] = p
    return T


def tensor(ixx, ixy, ixz, iyy, iyz, izz):
    return np.array([[ixx, ixy, ixz], [ixy, iyy, iyz], [ixz, iyz, izz]])


def floats(text, default="0 0 0"):
    return [float(v) for v in (text if text is not None else default).split()]


class Urdf:
    """A serial URDF read with xml.etree: joints in chain order from the root, link inertials."""

    def __init__(self, path):
        robot = ET.parse(path).getroot()
        self.links = {ln.get("name"): ln for ln in robot.findall("link")}
        by_parent = {}
        for j in robot.findall("joint"):
            by_parent.setdefault(j.find("parent").get("link"), []).append(j)
        children = {j.find("child").get("link") for js in by_parent.values() for j in js}
        (self.root,) = [n for n in self.links if n not in children]
        self.chain, link = [], self.root
        while link in by_parent:
            (j,) = by_parent[link]
            self.chain.append(j)
            link = j.find("child").get("link")

    @staticmethod
    def origin(elem):
        o = elem.find("origin")
        xyz = floats(o.get("xyz") if o is not None else None)
        r, p, y = floats(o.get("rpy") if o is not None else None)
        return homogeneous(rot_z(y) @ rot_y(p) @ rot_x(r), xyz)

    def moving(self):
        return [j for j in self.chain if j.get("type") != "fixed"]

    def frames(self, q):
        """{link name: pose in the root frame} at joint angles q (moving joints in order)."""
        T, out, k = np.eye(4), {self.root: np.eye(4)}, 0
        for j in self.chain:
            T = T @ self.origin(j)
            if j.get("type") != "fixed":
                axis = np.array(floats(j.find("axis").get("xyz")))
                assert np.allclose(axis, [0, 0, 1]), "axis z expected"
                T = T @ homogeneous(rot_z(q[k]))
                k += 1
            out[j.find("child").get("link")] = T
        return out

    def inertial(self, link):
        """(mass, centre of mass in the link frame, tensor in the link axes) of a link."""
        i = self.links[link].find("inertial")
        T = self.origin(i)
        a = i.find("inertia").attrib
        Ic = tensor(*(float(a[k]) for k in ("ixx", "ixy", "ixz", "iyy", "iyz", "izz")))
        R = T[:3, :3]
        return float(i.find("mass").get("value")), T[:3, 3], R @ Ic @ R.T


def ur_dh_frames(q):
    """UR's standard DH: ^{i-1}T_i = Rz(q_i) Tz(d_i) Tx(a_i) Rx(alpha_i); frames {1}..{6}."""
    T, out = np.eye(4), []
    for i in range(6):
        T = T @ homogeneous(rot_z(q[i])) @ homogeneous(p=[UR_A[i], 0, UR_D[i]]) @ \
            homogeneous(rot_x(UR_ALPHA[i]))
        out.append(T)
    return out


def geometric_jacobian(frames, joint_links, point):
    """6x6 [v; w] Jacobian of a point from the joint frames (z = axis, origin on it)."""
    J = np.zeros((6, 6))
    for k, link in enumerate(joint_links):
        z, o = frames[link][:3, 2], frames[link][:3, 3]
        J[:3, k] = np.cross(z, point - o)
        J[3:, k] = z
    return J


def ur_det_closed_form(q):
    a2, a3, d5 = UR_A[1], UR_A[2], UR_D[4]
    s3, s5 = math.sin(q[2]), math.sin(q[4])
    shoulder = a2 * math.cos(q[1]) + a3 * math.cos(q[1] + q[2]) + d5 * math.sin(q[1] + q[2] + q[3])
    return a2 * a3 * s3 * s5 * shoulder, shoulder


class Ur5eUrdf(unittest.TestCase):
    def setUp(self):
        self.urdf = Urdf(UR5E)
        self.links = [j.find("child").get("link") for j in self.urdf.moving()]
        self.rng = np.random.default_rng(16)

    def test_chain(self):
        self.assertEqual(self.urdf.root, "base_link")
        self.assertEqual([j.get("name") for j in self.urdf.moving()],
                         ["shoulder_pan_joint", "shoulder_lift_joint", "elbow_joint",
                          "wrist_1_joint", "wrist_2_joint", "wrist_3_joint"])
        self.assertEqual(self.urdf.chain[-1].find("child").get("link"), "tool0")

    def test_tool0_is_ur_dh_tool_pose(self):
        worst = 0.0
        for _ in range(50):
            q = self.rng.uniform(-math.pi, math.pi, 6)
            T = self.urdf.frames(q)["tool0"]
            worst = max(worst, np.abs(T - ur_dh_frames(q)[5]).max())
        print("UR5e tool0 vs UR standard DH, 50 random q: max |dT| = %.3g" % worst)
        self.assertLess(worst, 1e-9)

    def test_centres_of_mass_are_ur_dh_values(self):
        worst = 0.0
        for _ in range(20):
            q = self.rng.uniform(-math.pi, math.pi, 6)
            frames, dh = self.urdf.frames(q), ur_dh_frames(q)
            for i, link in enumerate(self.links):
                m, c, _ = self.urdf.inertial(link)
                self.assertEqual(m, UR_MASS[i])
                got = frames[link][:3, :3] @ c + frames[link][:3, 3]
                want = dh[i][:3, :3] @ np.array(UR_COM[i], float) + dh[i][:3, 3]
                worst = max(worst, np.abs(got - want).max())
        print("UR5e centres of mass in {0} vs UR's DH-frame values: max |dc| = %.3g m" % worst)
        self.assertLess(worst, 1e-12)

    def test_tensors_are_ur_description_tensors(self):
        worst = 0.0
        q = self.rng.uniform(-math.pi, math.pi, 6)
        frames, dh = self.urdf.frames(q), ur_dh_frames(q)
        for i, link in enumerate(self.links):
            _, _, I_link = self.urdf.inertial(link)
            R, Rdh = frames[link][:3, :3], dh[i][:3, :3]
            got = R @ I_link @ R.T
            want = Rdh @ tensor(*UR_TENSOR[i]) @ Rdh.T
            worst = max(worst, np.abs(got - want).max())
        print("UR5e inertia tensors in {0} vs ur_description's: max |dI| = %.3g" % worst)
        self.assertLess(worst, 1e-12)

    def test_link_frames_are_ur_description(self):
        worst, T = 0.0, np.eye(4)
        q = self.rng.uniform(-math.pi, math.pi, 6)
        frames = self.urdf.frames(q)
        for i, link in enumerate(self.links):
            x, y, z, r, p, w = UR_KIN[i]
            T = T @ homogeneous(rot_z(w) @ rot_y(p) @ rot_x(r), [x, y, z])
            T = T @ homogeneous(rot_z(q[i]))
            worst = max(worst, np.abs(frames[link] - T).max())
            self.assertEqual(list(self.urdf.inertial(link)[1]), UR_COG[i])
        print("UR5e link frames vs ur_description's default_kinematics: max |dT| = %.3g" % worst)
        self.assertLess(worst, 1e-9)

    def test_limits(self):
        efforts = [float(j.find("limit").get("effort")) for j in self.urdf.moving()]
        self.assertEqual(efforts, UR_TORQUE)

    def test_tool0_on_joint6_axis(self):
        q = self.rng.uniform(-math.pi, math.pi, 6)
        f = self.urdf.frames(q)
        w3, t0 = f["wrist_3_link"], f["tool0"]
        self.assertLess(np.abs(t0[:3, 2] - w3[:3, 2]).max(), 1e-15)
        self.assertLess(np.linalg.norm(np.cross(w3[:3, 2], t0[:3, 3] - w3[:3, 3])), 1e-15)


class Ur5eSidecar(unittest.TestCase):
    def setUp(self):
        with open(UR5E_SIDECAR, encoding="utf-8") as f:
            self.car = yaml.safe_load(f)
        self.urdf = Urdf(UR5E)
        self.links = [j.find("child").get("link") for j in self.urdf.moving()]

    def det_j(self, q):
        f = self.urdf.frames(q)
        return np.linalg.det(geometric_jacobian(f, self.links, f["tool0"][:3, 3]))

    def test_joints_named_as_urdf(self):
        self.assertEqual(list(self.car["joints"]), [j.get("name") for j in self.urdf.moving()])
        self.assertEqual(self.car["chain"], {"base_link": "base_link", "tip_link": "tool0"})

    def test_det_j_closed_form(self):
        rng = np.random.default_rng(5)
        worst = 0.0
        for _ in range(50):
            q = rng.uniform(-math.pi, math.pi, 6)
            worst = max(worst, abs(self.det_j(q) - ur_det_closed_form(q)[0]))
        print("UR5e det J (URDF) vs a2 a3 s3 s5 (a2 c2 + a3 c23 + d5 s234): max diff %.3g" % worst)
        self.assertLess(worst, 1e-12)

    def test_named_poses(self):
        poses = {k: np.radians(v) for k, v in self.car["poses_deg"].items()}
        s3 = {k: abs(math.sin(q[2])) for k, q in poses.items()}
        s5 = {k: abs(math.sin(q[4])) for k, q in poses.items()}
        sh = {k: abs(ur_det_closed_form(q)[1]) for k, q in poses.items()}
        for k, q in poses.items():
            print("UR5e pose %-17s |s3| %.3g  |s5| %.3g  |shoulder| %.3g m  det J %.3g"
                  % (k, s3[k], s5[k], sh[k], self.det_j(q)))
        self.assertLess(s5["wrist_singular"], 1e-15)
        self.assertGreater(min(s3["wrist_singular"], sh["wrist_singular"]), 0.1)
        self.assertLess(s3["elbow_singular"], 1e-15)
        self.assertGreater(min(s5["elbow_singular"], sh["elbow_singular"]), 0.1)
        self.assertLess(sh["shoulder_singular"], 1e-9)
        self.assertGreater(min(s3["shoulder_singular"], s5["shoulder_singular"]), 0.5)
        self.assertGreater(min(s3["ready"], s5["ready"], sh["ready"]), 0.1)


def mdh_frames(desc, q):
    """Craig's modified DH of an opspace YAML: ^{i-1}T_i = Rx(alpha) Tx(a) Rz(q) Tz(d)."""
    T, out = np.eye(4), []
    for i, j in enumerate(desc["joints"]):
        T = T @ homogeneous(rot_x(math.radians(j["alpha_deg"])), [j["a_m"], 0, 0]) @ \
            homogeneous(rot_z(q[i])) @ homogeneous(p=[0, 0, j["d_m"]])
        out.append(T)
    return out


class PumaUrdf(unittest.TestCase):
    def setUp(self):
        with open(PUMA_YAML, encoding="utf-8") as f:
            self.desc = yaml.safe_load(f)
        self.urdf = Urdf(PUMA_URDF)

    def test_committed_files_are_generated(self):
        r = subprocess.run([sys.executable, GENERATOR, "--check", PUMA_YAML],
                           capture_output=True, text=True)
        self.assertEqual(r.returncode, 0, r.stderr)

    def test_check_names_a_stale_file(self):
        with tempfile.TemporaryDirectory() as tmp:
            for ext in (".yaml", ".urdf", ".sidecar.yaml"):
                shutil.copy(PUMA_YAML[:-5] + ext, os.path.join(tmp, "puma560" + ext))
            with open(os.path.join(tmp, "puma560.sidecar.yaml"), "a") as f:
                f.write("# edited\n")
            r = subprocess.run([sys.executable, GENERATOR, "--check",
                                os.path.join(tmp, "puma560.yaml")], capture_output=True, text=True)
            self.assertEqual(r.returncode, 1)
            self.assertIn("puma560.sidecar.yaml: differs", r.stderr)
            self.assertNotIn("puma560.urdf: differs", r.stderr)

    def test_bad_description_one_line(self):
        with tempfile.TemporaryDirectory() as tmp:
            bad = os.path.join(tmp, "arm.yaml")
            with open(bad, "w") as f:
                f.write("name: arm\njoints: []\nlinks: []\n")
            r = subprocess.run([sys.executable, GENERATOR, bad], capture_output=True, text=True)
            self.assertEqual(r.returncode, 2)
            self.assertEqual(r.stderr.count("\n"), 1, r.stderr)
            self.assertIn("key 'joints': expected 6 entries, got 0", r.stderr)
            self.assertEqual(os.listdir(tmp), ["arm.yaml"])

    def test_sidecar_is_the_yaml(self):
        with open(PUMA_URDF[:-5] + ".sidecar.yaml", encoding="utf-8") as f:
            car = yaml.safe_load(f)
        for key in ("name", "gravity_mps2", "reflected_motor_inertia", "visual", "poses_deg"):
            self.assertEqual(car[key], self.desc[key], key)
        self.assertEqual(list(car["joints"]), [j["name"] for j in self.desc["joints"]])
        for j in self.desc["joints"]:
            self.assertEqual(car["joints"][j["name"]], {"motor": j["motor"],
                                                         "friction": j["friction"]})

    def test_frames_are_the_yaml_table(self):
        rng = np.random.default_rng(560)
        links = [ln["name"] for ln in self.desc["links"]]
        worst = 0.0
        for _ in range(50):
            q = rng.uniform(-math.pi, math.pi, 6)
            f, want = self.urdf.frames(q), mdh_frames(self.desc, q)
            worst = max(worst, max(np.abs(f[links[i]] - want[i]).max() for i in range(6)))
        print("PUMA URDF frames {1}..{6} vs the YAML's modified DH, 50 random q: max %.3g" % worst)
        self.assertLess(worst, 1e-15)

    def test_inertials_and_limits_are_the_yaml(self):
        for j, ln, uj in zip(self.desc["joints"], self.desc["links"], self.urdf.moving()):
            m, c, I = self.urdf.inertial(ln["name"])
            ixx, iyy, izz, ixy, iyz, ixz = ln["inertia_kgm2"]
            self.assertEqual(m, ln["mass_kg"])
            self.assertEqual(list(c), ln["com_m"])
            self.assertTrue((I == tensor(ixx, ixy, ixz, iyy, iyz, izz)).all())
            lim = uj.find("limit")
            self.assertEqual(float(lim.get("lower")), j["range_deg"][0] * (math.pi / 180.0))
            self.assertEqual(float(lim.get("upper")), j["range_deg"][1] * (math.pi / 180.0))
            self.assertEqual(float(lim.get("effort")), j["torque_limit_Nm"])


if __name__ == "__main__":
    unittest.main()
