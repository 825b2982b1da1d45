#!/usr/bin/env python3
"""Writes the example URDF files from published standard-DH tables (run from anywhere; writes next to this file).

Each revolute joint i of a standard-DH arm moves as Rz(q_i) followed by the fixed Rz(offset_i)·Tz(d_i)·Tx(a_i)·Rx(α_i);
in URDF terms joint i+1's <origin> is that fixed transform of joint i, every <axis> is z, and a fixed joint to the
`tool0` link carries the last one. URDF lengths are metres. The XML is built with xml.etree (escaping included).

    python3 examples/robots/dh_to_urdf.py            # rewrite the files
    python3 examples/robots/dh_to_urdf.py --check    # exit 1 when a committed file differs
"""
import math
import pathlib
import sys
import xml.etree.ElementTree as ET

PI = math.pi
DEG = PI / 180

# name, description, rows (alpha [rad], a [m], d [m], theta offset [rad], lower, upper [rad], velocity [rad/s]), and
# the collision radii [m] of link1..link6 (assumed outer radii of the housings: the tables give no geometry).
ARMS = {
    "ur5e": (
        "Universal Robots UR5e: published DH parameters (no spherical wrist: axes 2-4 parallel); "
        "ranges +-360 deg (elbow +-180 deg), speeds 180 deg/s",
        [
            (PI / 2, 0.0, 0.1625, 0.0, -2 * PI, 2 * PI, PI),
            (0.0, -0.425, 0.0, 0.0, -2 * PI, 2 * PI, PI),
            (0.0, -0.3922, 0.0, 0.0, -PI, PI, PI),
            (PI / 2, 0.0, 0.1333, 0.0, -2 * PI, 2 * PI, PI),
            (-PI / 2, 0.0, 0.0997, 0.0, -2 * PI, 2 * PI, PI),
            (0.0, 0.0, 0.0996, 0.0, -2 * PI, 2 * PI, PI),
        ],
        [0.075, 0.06, 0.05, 0.045, 0.045, 0.04],
    ),
    "irb120": (
        "ABB IRB 120: link lengths 290/270/70/302/72 mm from the product specification (spherical wrist); "
        "axis ranges and maximum speeds from the same",
        [
            (-PI / 2, 0.0, 0.290, 0.0, -165 * DEG, 165 * DEG, 250 * DEG),
            (0.0, 0.270, 0.0, -PI / 2, -110 * DEG, 110 * DEG, 250 * DEG),
            (-PI / 2, 0.070, 0.0, 0.0, -110 * DEG, 70 * DEG, 250 * DEG),
            (PI / 2, 0.0, 0.302, 0.0, -160 * DEG, 160 * DEG, 320 * DEG),
            (-PI / 2, 0.0, 0.0, 0.0, -120 * DEG, 120 * DEG, 320 * DEG),
            (0.0, 0.0, 0.072, 0.0, -400 * DEG, 400 * DEG, 420 * DEG),
        ],
        [0.07, 0.06, 0.05, 0.045, 0.04, 0.03],
    ),
    "paper_arm": (
        "The paper's casting-sorting arm: Table 1 read as standard DH, Table 2 ranges and speeds "
        "(the same arm as examples/paper_robot.yaml)",
        [
            (-PI / 2, 0.032, 0.080, 0.0, -1.92, 2.79, 1.48),
            (0.0, 0.108, 0.0, -PI / 2, -1.75, 1.75, 1.05),
            (-PI / 2, 0.020, 0.0, 0.0, -2.09, 1.05, 1.13),
            (PI / 2, 0.0, 0.175, 0.0, -3.14, 3.14, 3.49),
            (-PI / 2, 0.0, 0.0, 0.0, -3.49, 2.09, 3.49),
            (0.0, 0.0, 0.020, 0.0, -6.28, 6.28, 7.85),
        ],
        [0.03, 0.03, 0.025, 0.02, 0.02, 0.015],
    ),
}


# Mass properties per link: mass [kg] and centre of mass in the DH frame of the link (None: halfway along the DH
# offset), and the joint torque limits [N m] (URDF effort). The inertia about the centre of mass is a solid cylinder
# along the offset with the collision radius (length at least its diameter): tables of these arms publish no tensors.
DYNAMICS = {
    # Universal Robots' published dynamics parameters of the UR5e (masses, centres of mass in its DH frames);
    # joint torque limits 150 N m (size-3 joints) and 28 N m (size-1 wrist joints).
    "ur5e": (
        [
            (3.761, (0.0, -0.02561, 0.00193)),
            (8.058, (0.2125, 0.0, 0.11336)),
            (2.846, (0.15, 0.0, 0.0265)),
            (1.37, (0.0, -0.0018, 0.01634)),
            (1.3, (0.0, 0.0018, 0.01634)),
            (0.365, (0.0, 0.0, -0.001159)),
        ],
        [150.0, 150.0, 150.0, 28.0, 28.0, 28.0],
    ),
    # Assumed (the paper gives no masses or motors): the same values as armtraj::robot::paper_robot().
    "paper_arm": (
        [(1.2, None), (1.0, None), (0.6, None), (0.5, None), (0.3, None), (0.1, None)],
        [12.0, 12.0, 6.0, 2.0, 2.0, 1.0],
    ),
}


def matmul(A, B):
    return [[sum(A[i][k] * B[k][j] for k in range(4)) for j in range(4)] for i in range(4)]


def post(alpha, a, d, offset):
    """Rz(offset)·Tz(d)·Tx(a)·Rx(alpha) as a 4×4 list."""
    co, so, ca, sa = math.cos(offset), math.sin(offset), math.cos(alpha), math.sin(alpha)
    rz = [[co, -so, 0, 0], [so, co, 0, 0], [0, 0, 1, 0], [0, 0, 0, 1]]
    t = [[1, 0, 0, a], [0, 1, 0, 0], [0, 0, 1, d], [0, 0, 0, 1]]
    rx = [[1, 0, 0, 0], [0, ca, -sa, 0], [0, sa, ca, 0], [0, 0, 0, 1]]
    return matmul(matmul(rz, t), rx)


def fmt(x):
    x = 0.0 if abs(x) < 1e-15 else x
    return repr(x)


def origin(parent, T):
    """<origin xyz rpy> of T with R = Rz(yaw)·Ry(pitch)·Rx(roll) (URDF's fixed-axis convention)."""
    pitch = math.atan2(-T[2][0], math.hypot(T[0][0], T[1][0]))
    roll = math.atan2(T[2][1], T[2][2])
    yaw = math.atan2(T[1][0], T[0][0])
    ET.SubElement(parent, "origin", xyz=" ".join(fmt(T[i][3]) for i in range(3)),
                  rpy=" ".join(fmt(v) for v in (roll, pitch, yaw)))


def z_onto(u):
    """A 4×4 rotation taking z onto the unit vector u."""
    x, y, z = u
    if z < -1 + 1e-12:
        return [[1, 0, 0, 0], [0, -1, 0, 0], [0, 0, -1, 0], [0, 0, 0, 1]]
    k = 1 / (1 + z)  # Rodrigues for the axis z × u = (−y, x, 0)
    return [[1 - k * x * x, -k * x * y, x, 0], [-k * x * y, 1 - k * y * y, y, 0], [-x, -y, z, 0], [0, 0, 0, 1]]


def collision(link, radius, T):
    """A sphere at the link's joint and a cylinder along its DH offset (the translation of T)."""
    c = ET.SubElement(link, "collision")
    ET.SubElement(ET.SubElement(c, "geometry"), "sphere", radius=fmt(radius))
    p = [T[i][3] for i in range(3)]
    length = math.sqrt(sum(v * v for v in p))
    if length < 1e-9:
        return
    R = z_onto([v / length for v in p])
    for i in range(3):
        R[i][3] = p[i] / 2
    c = ET.SubElement(link, "collision")
    origin(c, R)
    ET.SubElement(ET.SubElement(c, "geometry"), "cylinder", radius=fmt(radius), length=fmt(length))


def inertial(link, mass, com_dh, radius, T):
    """<inertial> in the link's frame: the centre of mass T·com_dh (halfway along T's offset when None), a solid
    cylinder's inertia about it along the offset."""
    p = [T[i][3] for i in range(3)]
    length = math.sqrt(sum(v * v for v in p))
    if com_dh is None:
        com = [v / 2 for v in p]
    else:
        com = [sum(T[i][k] * com_dh[k] for k in range(3)) + T[i][3] for i in range(3)]
    u = [v / length for v in p] if length > 1e-9 else [0.0, 0.0, 1.0]
    l = max(length, 2 * radius)
    axial, across = mass * radius * radius / 2, mass * (3 * radius * radius + l * l) / 12
    I = [[axial * u[i] * u[j] + across * ((1.0 if i == j else 0.0) - u[i] * u[j]) for j in range(3)] for i in range(3)]
    el = ET.SubElement(link, "inertial")
    ET.SubElement(el, "origin", xyz=" ".join(fmt(v) for v in com), rpy="0.0 0.0 0.0")
    ET.SubElement(el, "mass", value=fmt(mass))
    ET.SubElement(el, "inertia", ixx=fmt(I[0][0]), ixy=fmt(I[0][1]), ixz=fmt(I[0][2]), iyy=fmt(I[1][1]),
                  iyz=fmt(I[1][2]), izz=fmt(I[2][2]))


def urdf(name, description, rows, radii):
    robot = ET.Element("robot", name=name)
    robot.append(ET.Comment(" " + description + "; written by examples/robots/dh_to_urdf.py "))
    links = ["base_link"] + [f"link{i + 1}" for i in range(len(rows))] + ["tool0"]
    masses, efforts = DYNAMICS.get(name, (None, [0.0] * len(rows)))
    for k, link in enumerate(links):
        el = ET.SubElement(robot, "link", name=link)
        if 1 <= k <= len(rows):
            if masses:
                inertial(el, *masses[k - 1], radii[k - 1], post(*rows[k - 1][:4]))
            collision(el, radii[k - 1], post(*rows[k - 1][:4]))
    placement = [[1 if i == j else 0 for j in range(4)] for i in range(4)]
    for i, (alpha, a, d, offset, lower, upper, velocity) in enumerate(rows):
        j = ET.SubElement(robot, "joint", name=f"joint{i + 1}", type="revolute")
        ET.SubElement(j, "parent", link=links[i])
        ET.SubElement(j, "child", link=links[i + 1])
        origin(j, placement)
        ET.SubElement(j, "axis", xyz="0 0 1")
        ET.SubElement(j, "limit", lower=fmt(lower), upper=fmt(upper), velocity=fmt(velocity), effort=fmt(efforts[i]))
        placement = post(alpha, a, d, offset)
    j = ET.SubElement(robot, "joint", name="flange", type="fixed")
    ET.SubElement(j, "parent", link=links[-2])
    ET.SubElement(j, "child", link="tool0")
    origin(j, placement)
    ET.indent(robot)
    return '<?xml version="1.0"?>\n' + ET.tostring(robot, encoding="unicode") + "\n"


def main():
    here = pathlib.Path(__file__).resolve().parent
    check = "--check" in sys.argv[1:]
    differs = []
    for name, (description, rows, radii) in ARMS.items():
        path = here / f"{name}.urdf"
        text = urdf(name, description, rows, radii)
        if check:
            if not path.is_file() or path.read_text() != text:
                differs.append(path.name)
        else:
            path.write_text(text)
    if differs:
        print("differs from dh_to_urdf.py: " + ", ".join(differs), file=sys.stderr)
        return 1
    return 0


if __name__ == "__main__":
    sys.exit(main())
