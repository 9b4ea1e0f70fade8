"""Writes Rocky 8's URDF to standard output (`python3 scripts/rocky8_urdf.py >
assets/rovers/rocky8.urdf`) from the bodies of assets/rovers/rocky8.ron: each body's mass parts
combined into one inertial (mass, centre of mass, inertia about it) with the formulas of
crates/coresim-core/src/model/family.rs MassProps (cylinder, box, point masses, parallel axis), in the same float order."""
import math, sys

def outer(d):
    return [[d[i] * d[j] for j in range(3)] for i in range(3)]

def cylinder(m, c, axis, r, l):
    axial = 0.5 * m * r * r
    perp = m * (3.0 * r * r + l * l) / 12.0
    n = math.sqrt(sum(a * a for a in axis))
    a = [x / n for x in axis]
    o = outer(a)
    if sorted(a) == [0.0, 0.0, 1.0]:  # along a body axis: axial about it, perp about the others
        I = [[(axial if a[i] == 1.0 else perp) if i == j else 0.0 for j in range(3)] for i in range(3)]
    else:
        I = [[(perp if i == j else 0.0) + o[i][j] * (axial - perp) for j in range(3)] for i in range(3)]
    return (m, list(c), I)

def boxed(m, c, size):
    x, y, z = [s * s for s in size]
    d = [(y + z) * (m / 12.0), (x + z) * (m / 12.0), (x + y) * (m / 12.0)]
    return (m, list(c), [[d[i] if i == j else 0.0 for j in range(3)] for i in range(3)])

def combine(parts):
    mass = 0.0
    for p in parts:
        mass += p[0]
    com = [0.0, 0.0, 0.0]
    for p in parts:
        com = [com[i] + p[1][i] * p[0] for i in range(3)]
    com = [x / mass for x in com]
    I = [[0.0] * 3 for _ in range(3)]
    for (m, c, Ip) in parts:
        d = [c[i] - com[i] for i in range(3)]
        l2 = d[0] * d[0] + d[1] * d[1] + d[2] * d[2]
        o = outer(d)
        I = [[I[i][j] + (Ip[i][j] + ((l2 if i == j else 0.0) - o[i][j]) * m) for j in range(3)] for i in range(3)]
    return (mass, com, I)

def point_masses(m, points):
    each = m / len(points)
    return combine([(each, list(p), [[0.0] * 3 for _ in range(3)]) for p in points])

def f(x):
    """Shortest text that reads back as exactly this double (at most 17 significant digits)."""
    x = float(x)
    if x == 0:
        return "0"
    if x == int(x) and abs(x) < 1e15:
        return str(int(x))
    return repr(x)

def v(xs):
    return " ".join(f(x) for x in xs)

HALF_PI = math.pi / 2
def inertial(p, indent="    "):
    m, c, I = p
    return (f'{indent}<inertial>\n'
            f'{indent}  <origin xyz="{v(c)}"/>\n'
            f'{indent}  <mass value="{f(m)}"/>\n'
            f'{indent}  <inertia ixx="{f(I[0][0])}" ixy="{f(I[0][1])}" ixz="{f(I[0][2])}" '
            f'iyy="{f(I[1][1])}" iyz="{f(I[1][2])}" izz="{f(I[2][2])}"/>\n'
            f'{indent}</inertial>\n')

def rpy_z_onto(d):
    """rpy turning a cylinder's z onto direction d: Rz(yaw)·Ry(pitch)."""
    pitch = math.atan2(math.hypot(d[0], d[1]), d[2])
    yaw = math.atan2(d[1], d[0]) if math.hypot(d[0], d[1]) > 0 else 0.0
    return (0.0, pitch, yaw)

def origin(xyz, rpy=(0.0, 0.0, 0.0)):
    s = f'<origin xyz="{v(xyz)}"'
    if any(rpy):
        s += f' rpy="{v(rpy)}"'
    return s + "/>"

def cyl(tag, center, rpy, r, l, indent="    "):
    return (f'{indent}<{tag}>\n{indent}  {origin(center, rpy)}\n'
            f'{indent}  <geometry><cylinder radius="{f(r)}" length="{f(l)}"/></geometry>\n{indent}</{tag}>\n')

def segment(a, b, r, tag="visual"):
    d = [b[i] - a[i] for i in range(3)]
    c = [0.5 * (a[i] + b[i]) for i in range(3)]
    return cyl(tag, c, rpy_z_onto(d), r, math.sqrt(sum(x * x for x in d)))

def box(center, size, indent="    "):
    return (f'{indent}<visual>\n{indent}  {origin(center)}\n'
            f'{indent}  <geometry><box size="{v(size)}"/></geometry>\n{indent}</visual>\n')

out = []
w = out.append
w('<?xml version="1.0"?>\n')
w('''<!-- Rocky 8, the JPL research rover coresim simulates coring rock: the same rover as
     assets/rovers/rocky8.ron (and the parametric family's default, `rover: (wheels: 6)`), as URDF.

     A six-wheel rocker-bogie: a rocker each side on the chassis, coupled by the differential (the right
     rocker mimics the left with multiplier -1), a bogie at each rocker's rear carrying the middle and
     rear wheels; a 5-DOF arm (yaw, three pitches, roll) at the front left of the chassis top and the
     coring tool fixed on the roll flange. Every frame is parallel to the rover's at zero joint angles
     (x forward, y left, z up); the chassis origin is its centre of mass, 0.32 m above the ground.

     Each link's inertial is its rocky8.ron body's mass parts (boxes, cylinders, point masses) combined
     about their centre of mass. The chassis mass is scaled by the scenario's total_mass_kg (62 kg).
     What URDF cannot say, the scenario does (rover: Urdf(..)): which links are wheels (each needs its
     collision cylinder: radius, width and axle), the arm's base link and the tool link (its collision
     cylinder runs from the mount to the tip). Joint limits here are coresim's defaults for the
     documentation of the file: coresim takes the stops and rates from the scenario's `limits`.
     Masses: kg; lengths: m; inertias: kg m^2; angles: rad. -->
''')
w('<robot name="Rocky 8">\n')

Z = [0.0, 0.0, 0.0]
def link(name, mass, visuals="", collisions=""):
    w(f'  <link name="{name}">\n' + inertial(mass) + visuals + collisions + '  </link>\n')

# Chassis.
link("chassis", boxed(42.6, Z, (0.60, 0.40, 0.15)),
     box(Z, (0.60, 0.40, 0.15)) + segment((-0.15, 0.0, 0.075), (-0.15, 0.0, 0.525), 0.018)
     + box((-0.15, 0.0, 0.555), (0.08, 0.20, 0.07)))
# Rockers and bogies.
for side, s in (("l", 1.0), ("r", -1.0)):
    front, rear = (0.38, s * 0.0865, -0.15), (-0.19, 0.0, -0.07)
    link(f"rocker_{side}", point_masses(1.5, [Z, front, rear]),
         segment(Z, front, 0.015) + segment(Z, rear, 0.015))
for side, s in (("l", 1.0), ("r", -1.0)):
    mid, rear = (0.19, s * 0.0865, -0.08), (-0.19, s * 0.0865, -0.08)
    link(f"bogie_{side}", point_masses(1.0, [Z, mid, rear]),
         segment(Z, mid, 0.013) + segment(Z, rear, 0.013))
# Wheels: cylinders along y (rpy turns a cylinder's z onto y).
WHEEL_RPY = (-HALF_PI, 0.0, 0.0)
for name in ("lf", "lm", "lr", "rf", "rm", "rr"):
    link(f"wheel_{name}", cylinder(1.5, Z, (0.0, 1.0, 0.0), 0.1, 0.123),
         cyl("visual", Z, WHEEL_RPY, 0.1, 0.123), cyl("collision", Z, WHEEL_RPY, 0.1, 0.123))
# Arm links: the yaw turret along z, the others along x.
X_RPY = (0.0, HALF_PI, 0.0)
def arm_link(name, m, length, r, along_z=False):
    axis = (0.0, 0.0, 1.0) if along_z else (1.0, 0.0, 0.0)
    c = [a * 0.5 * length for a in axis]
    rpy = (0.0, 0.0, 0.0) if along_z else X_RPY
    link(name, cylinder(m, c, axis, r, length),
         cyl("visual", c, rpy, r, length), cyl("collision", c, rpy, r, length))
arm_link("arm_yaw", 0.8, 0.08, 0.045, along_z=True)
arm_link("arm_shoulder", 1.2, 0.30, 0.03)
arm_link("arm_elbow", 1.0, 0.30, 0.028)
arm_link("arm_wrist", 0.5, 0.08, 0.03)
arm_link("arm_roll", 0.4, 0.06, 0.035)
arm_link("tool", 1.5, 0.25, 0.04)

def joint(name, kind, parent, child, xyz, axis=None, limit=None, mimic=None, comment=None):
    s = ""
    if comment:
        s += f'  <!-- {comment} -->\n'
    s += f'  <joint name="{name}" type="{kind}">\n    <parent link="{parent}"/>\n    <child link="{child}"/>\n'
    s += f'    {origin(xyz)}\n'
    if axis:
        s += f'    <axis xyz="{v(axis)}"/>\n'
    if limit:
        lo, hi, effort, vel = limit
        s += f'    <limit lower="{f(lo)}" upper="{f(hi)}" effort="{f(effort)}" velocity="{f(vel)}"/>\n'
    if mimic:
        s += f'    <mimic joint="{mimic[0]}" multiplier="{f(mimic[1])}"/>\n'
    w(s + '  </joint>\n')

Y = (0.0, 1.0, 0.0)
rad = math.radians
rocker = (-rad(25.0), rad(25.0), 0.0, 100.0)
bogie = (-rad(35.0), rad(35.0), 0.0, 100.0)
joint("differential", "revolute", "chassis", "rocker_l", (0.0, 0.2435, -0.07), Y, rocker,
      comment="The suspension: passive joints (effort 0; velocity is nominal, they have no rate limit).")
joint("rocker_r", "revolute", "chassis", "rocker_r", (0.0, -0.2435, -0.07), Y, rocker,
      mimic=("differential", -1.0), comment="The differential: the right rocker turns opposite to the left.")
joint("bogie_l", "revolute", "rocker_l", "bogie_l", (-0.19, 0.0, -0.07), Y, bogie)
joint("bogie_r", "revolute", "rocker_r", "bogie_r", (-0.19, 0.0, -0.07), Y, bogie)
wheels = [("lf", "rocker_l", (0.38, 0.0865, -0.15)), ("lm", "bogie_l", (0.19, 0.0865, -0.08)),
          ("lr", "bogie_l", (-0.19, 0.0865, -0.08)), ("rf", "rocker_r", (0.38, -0.0865, -0.15)),
          ("rm", "bogie_r", (0.19, -0.0865, -0.08)), ("rr", "bogie_r", (-0.19, -0.0865, -0.08))]
for i, (name, parent, xyz) in enumerate(wheels):
    joint(f"wheel_{name}", "continuous", parent, f"wheel_{name}", xyz, Y,
          comment="The wheels turn on their axles; coresim brakes them while coring." if i == 0 else None)
arm = [("joint1", "chassis", "arm_yaw", (0.26, 0.14, 0.075), (0.0, 0.0, 1.0), 190.0, 80.0, 1.5),
       ("joint2", "arm_yaw", "arm_shoulder", (0.0, 0.0, 0.08), Y, 100.0, 160.0, 1.5),
       ("joint3", "arm_shoulder", "arm_elbow", (0.30, 0.0, 0.0), Y, 160.0, 110.0, 1.5),
       ("joint4", "arm_elbow", "arm_wrist", (0.30, 0.0, 0.0), Y, 120.0, 60.0, 2.0),
       ("joint5", "arm_wrist", "arm_roll", (0.08, 0.0, 0.0), (1.0, 0.0, 0.0), 1000.0, 30.0, 10.0)]
for i, (name, parent, child, xyz, axis, deg, effort, vel) in enumerate(arm):
    joint(name, "revolute", parent, child, xyz, axis, (-rad(deg), rad(deg), effort, vel),
          comment="The arm: yaw, shoulder, elbow and wrist pitches, roll about the tool axis." if i == 0 else None)
joint("tool_flange", "fixed", "arm_roll", "tool", (0.06, 0.0, 0.0),
      comment="The coring tool on the roll flange: its cylinder runs from the mount (the force-torque sensor) to the bit's tip.")
w('</robot>\n')
sys.stdout.write("".join(out))
