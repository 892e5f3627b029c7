# SPDX-License-Identifier: MIT
"""The course's loop (F5) for particles and spheres in 3D: forces F6-F9, Euler F4 (or semi-implicit), then
collision_passes sweeps (F16) of sphere pairs (F13, F14, F15) and static planes, spheres and triangles (F10, F11,
F12).

Every expression keeps the operands and the order of core's code (core/engine/core_engine.cpp, core/forces,
core/integrators/euler.cpp, core/collision, core/response), so that the rounding is the same and the numbers
match core's to the last bit. A dot product of 3-vectors is (a.x b.x + a.y b.y) + a.z b.z, as Eigen sums it.
"""
import math

from broadphase import find_pairs


def dot3(ax, ay, az, bx, by, bz):
    return (ax * bx + ay * by) + az * bz


def cross3(ax, ay, az, bx, by, bz):
    return (ay * bz - az * by, az * bx - ax * bz, ax * by - ay * bx)


def divide(a, b):
    """a / b as IEEE 754 gives it (Python raises on a zero divisor; C++ gives an infinity or a NaN)."""
    if b != 0.0:
        return a / b
    if a != a or a == 0.0:
        return math.nan
    return math.copysign(math.inf, a) * math.copysign(1.0, b)


class Plane:
    def __init__(self, data):
        self.name = data["name"]
        self.point = tuple(data["point"])
        self.normal = tuple(data["normal"])  # unit, as core holds it


class StaticSphere:
    def __init__(self, data):
        self.name = data["name"]
        self.center = tuple(data["center"])
        self.radius = data["radius"]


class Triangle:
    def __init__(self, data):
        self.name = data["name"]
        self.a, self.b, self.c = (tuple(v) for v in data["vertices"])
        # (b - a) x (c - a): the normal unnormalised (the inside test) and normalised (the plane test), as core.
        ab = tuple(q - p for p, q in zip(self.a, self.b))
        ac = tuple(q - p for p, q in zip(self.a, self.c))
        self.area_normal = cross3(*ab, *ac)
        length_squared = dot3(*self.area_normal, *self.area_normal)
        root = math.sqrt(length_squared)
        self.normal = tuple(c / root for c in self.area_normal) if length_squared > 0.0 else self.area_normal


class PointWorld:
    """Particles and spheres: the state as lists of coordinates, body i at index i."""

    def __init__(self, scene, symplectic, mistakes):
        self.symplectic = symplectic
        self.mistakes = mistakes
        self.dt = scene["dt"]
        self.passes = scene["solver"]["collision_passes"]
        gravity = scene["gravity"]
        if "gravity-sign" in mistakes:  # F6 with the sign of g reversed (a mistake kept for verify)
            gravity = [-g for g in gravity]
        self.gx, self.gy, self.gz = gravity
        bodies = scene["bodies"]
        self.names = [b["name"] for b in bodies]
        index = {name: i for i, name in enumerate(self.names)}
        self.x = [b["position"][0] for b in bodies]
        self.y = [b["position"][1] for b in bodies]
        self.z = [b["position"][2] for b in bodies]
        self.vx = [b["velocity"][0] for b in bodies]
        self.vy = [b["velocity"][1] for b in bodies]
        self.vz = [b["velocity"][2] for b in bodies]
        self.inv_mass = [1.0 / b["mass"] for b in bodies]
        self.radius = [b["radius"] for b in bodies]
        self.damping = [b["damping"] for b in bodies]
        # F10 against static colliders: the centre minus r, or the centre alone (a mistake kept for verify).
        self.static_radius = [0.0 if "no-radius" in mistakes else r for r in self.radius]
        self.planes = [Plane(p) for p in scene["planes"]]
        self.spheres = [StaticSphere(s) for s in scene["static_spheres"]]
        self.triangles = [Triangle(t) for t in scene["triangles"]]
        self.springs = []
        for s in scene["springs"]:
            ends = [index[name] for name in s["bodies"]]
            anchor = tuple(s["anchor"]) if len(ends) == 1 else None
            # x1 is the anchor or the first body, x2 the other end.
            self.springs.append((anchor, ends[0], ends[-1], s["k"], s["rest_length"]))
        self.attractions = []
        for f in scene["attractions"]:
            a, b = (index[name] for name in f["bodies"])
            self.attractions.append((a, b, f["G"] * bodies[a]["mass"] * bodies[b]["mass"]))
        n = len(bodies)
        self.pair_restitution = {}
        self.static_restitution = [dict() for _ in range(n)]
        for c in scene["contacts"]:
            i = index[c["body"]]
            if c["other_kind"] == "body":
                self.pair_restitution[i * n + index[c["other"]]] = c["restitution"]
            else:
                self.static_restitution[i][c["other"]] = c["restitution"]
        self.default_restitution = scene["default_material"]["restitution"]
        self.previous = None

    # One step, in the order of CoreEngine::step.
    def step(self):
        self.previous = (self.x[:], self.y[:], self.z[:])  # x(t), for the plane-crossing test of triangles
        fx, fy, fz = self.forces()
        self.integrate(fx, fy, fz)
        for _ in range(self.passes):  # F16
            if len(self.x) > 1:
                self.resolve_pairs()
            self.resolve_statics()

    def forces(self):
        """F6-F9 at t, summed per body as core's ForceField does."""
        x, y, z, vx, vy, vz = self.x, self.y, self.z, self.vx, self.vy, self.vz
        gx, gy, gz = self.gx, self.gy, self.gz
        fx, fy, fz = [], [], []
        for i, inv_mass in enumerate(self.inv_mass):
            mass = 1.0 / inv_mass  # core weighs with 1/invMass, as its integrators divide by m with invMass
            k = -self.damping[i]
            fx.append(mass * gx + k * vx[i])  # F6 weight m g, F7 damping -k v
            fy.append(mass * gy + k * vy[i])
            fz.append(mass * gz + k * vz[i])
        for anchor, a, b, k, rest in self.springs:  # F8 (corrected): on x2, -k (|d| - l) d/|d|
            x1 = anchor if anchor is not None else (x[a], y[a], z[a])
            dx, dy, dz = x[b] - x1[0], y[b] - x1[1], z[b] - x1[2]
            r = math.sqrt(dot3(dx, dy, dz, dx, dy, dz))
            if r == 0.0:
                continue
            scale = divide(-k * (r - rest), r)
            f = (scale * dx, scale * dy, scale * dz)
            fx[b] += f[0]
            fy[b] += f[1]
            fz[b] += f[2]
            if anchor is None:
                fx[a] -= f[0]
                fy[a] -= f[1]
                fz[a] -= f[2]
        for a, b, g_m1_m2 in self.attractions:  # F9 (corrected): on x2, -G m1 m2 d/|d|^3
            dx, dy, dz = x[b] - x[a], y[b] - y[a], z[b] - z[a]
            r = math.sqrt(dot3(dx, dy, dz, dx, dy, dz))
            scale = divide(-g_m1_m2 * 1.0 * 1.0, r * r * r)
            f = (scale * dx, scale * dy, scale * dz)
            fx[b] += f[0]
            fy[b] += f[1]
            fz[b] += f[2]
            fx[a] -= f[0]
            fy[a] -= f[1]
            fz[a] -= f[2]
        return fx, fy, fz

    def integrate(self, fx, fy, fz):
        """F4: x += v_old dt, v += F/m dt; or semi-implicit Euler: v first, then x += v_new dt."""
        dt = self.dt
        x, y, z, vx, vy, vz = self.x, self.y, self.z, self.vx, self.vy, self.vz
        force_over_mass = "force-not-over-mass" not in self.mistakes
        for i, inv_mass in enumerate(self.inv_mass):
            f = (fx[i], fy[i], fz[i])
            if not force_over_mass:  # v += F dt: the force multiplied by m before F4 divides it (a mistake)
                f = (f[0] / inv_mass, f[1] / inv_mass, f[2] / inv_mass)
            h = inv_mass * dt
            if not self.symplectic:
                x[i] += vx[i] * dt
                y[i] += vy[i] * dt
                z[i] += vz[i] * dt
            vx[i] += f[0] * h
            vy[i] += f[1] * h
            vz[i] += f[2] * h
            if self.symplectic:
                x[i] += vx[i] * dt
                y[i] += vy[i] * dt
                z[i] += vz[i] * dt

    def restitution_of_pair(self, i, j):
        return self.pair_restitution.get(i * len(self.x) + j, self.default_restitution)

    def resolve_pairs(self):
        """F29 on the positions at the start of the sweep, then each pair that overlaps now, in (i, j) order."""
        x, y, z, vx, vy, vz = self.x, self.y, self.z, self.vx, self.vy, self.vz
        radius, inv_mass = self.radius, self.inv_mass
        mistakes = self.mistakes
        for i, j in find_pairs(x, y, z, radius):
            if radius[i] == 0.0 and radius[j] == 0.0:
                continue  # two points never meet
            # F13: D = |p2 - p1| - r1 - r2, overlap when negative.
            nx, ny, nz = x[j] - x[i], y[j] - y[i], z[j] - z[i]
            nn = dot3(nx, ny, nz, nx, ny, nz)
            depth = math.sqrt(nn) - radius[i] - radius[j]
            if not depth < 0.0:
                continue
            e = self.restitution_of_pair(i, j)
            im1, im2 = inv_mass[i], inv_mass[j]
            # F14: j = -(1 + e)(v2 - v1).N / ((1/m1 + 1/m2) N.N), only while approaching (corrected form).
            e14 = e - 1.0 if "e-for-one-plus-e" in mistakes else e
            approach = dot3(vx[j] - vx[i], vy[j] - vy[i], vz[j] - vz[i], nx, ny, nz)
            if not approach >= 0.0 or "separating-impulse" in mistakes:
                impulse = divide(-(1.0 + e14) * approach, (im1 + im2) * nn)
                a, b = impulse * im1, impulse * im2
                vx[i] -= a * nx
                vy[i] -= a * ny
                vz[i] -= a * nz
                vx[j] += b * nx
                vy[j] += b * ny
                vz[j] += b * nz
            # F15 (corrected): p1 += (1 + e) m2/(m1 + m2) D u, p2 -= (1 + e) m1/(m1 + m2) D u, u = N/|N|.
            if "no-correction" in mistakes or nn == 0.0:
                continue
            e15 = self.correction_restitution(e)
            root = math.sqrt(nn)
            ux, uy, uz = nx / root, ny / root, nz / root
            w1 = im1 / (im1 + im2)
            w2 = 1.0 - w1
            a = (1.0 + e15) * w1 * depth
            b = (1.0 + e15) * w2 * depth
            x[i] += a * ux
            y[i] += a * uy
            z[i] += a * uz
            x[j] -= b * ux
            y[j] -= b * uy
            z[j] -= b * uz

    def correction_restitution(self, e):
        """The e of F12's and F15's factor 1 + e: e; 0 (the depth alone) or e - 1 (e alone) under a mistake."""
        if "depth-correction" in self.mistakes:
            return 0.0
        if "e-for-one-plus-e" in self.mistakes:
            return e - 1.0
        return e

    def resolve_statics(self):
        """Each body against the planes, then the static spheres, then the triangles it touches, in order."""
        x, y, z = self.x, self.y, self.z
        px, py, pz = self.previous
        for i in range(len(x)):
            r = self.static_radius[i]
            restitution = self.static_restitution[i]
            for plane in self.planes:  # F10: behind the plane at t + dt
                ax, ay, az = plane.point
                nx, ny, nz = plane.normal
                s = dot3(x[i] - ax, y[i] - ay, z[i] - az, nx, ny, nz) - r
                if s < 0.0:
                    self.respond(i, plane.normal, s, restitution[plane.name])
            for sphere in self.spheres:  # a point against a sphere: the centre against R + r
                cx, cy, cz = sphere.center
                dx, dy, dz = x[i] - cx, y[i] - cy, z[i] - cz
                length = math.sqrt(dot3(dx, dy, dz, dx, dy, dz))
                normal = (dx / length, dy / length, dz / length) if length > 0.0 else (0.0, 1.0, 0.0)
                s = length - sphere.radius - r
                if s < 0.0:
                    self.respond(i, normal, s, restitution[sphere.name])
            for triangle in self.triangles:  # a point against a triangle: the plane crossed, then inside
                ax, ay, az = triangle.a
                nx, ny, nz = triangle.normal
                before = dot3(px[i] - ax, py[i] - ay, pz[i] - az, nx, ny, nz) - r
                after = dot3(x[i] - ax, y[i] - ay, z[i] - az, nx, ny, nz) - r
                if before >= 0.0 and after < 0.0 and self.projects_inside(i, triangle):
                    self.respond(i, triangle.normal, after, restitution[triangle.name])

    def projects_inside(self, i, triangle):
        """Same-side test: each edge x (p - its start) points along (b - a) x (c - a)."""
        p = (self.x[i], self.y[i], self.z[i])
        n = triangle.area_normal
        for start, end in ((triangle.a, triangle.b), (triangle.b, triangle.c), (triangle.c, triangle.a)):
            edge = (end[0] - start[0], end[1] - start[1], end[2] - start[2])
            to_p = (p[0] - start[0], p[1] - start[1], p[2] - start[2])
            if not dot3(*cross3(*edge, *to_p), *n) >= 0.0:
                return False
        return True

    def respond(self, i, normal, s, e):
        """F11 while approaching, then F12: x += (1 + e)(H - x) with H - x = -s n."""
        nx, ny, nz = normal
        vx, vy, vz = self.vx[i], self.vy[i], self.vz[i]
        if dot3(vx, vy, vz, nx, ny, nz) < 0.0 or "separating-impulse" in self.mistakes:
            if "whole-restitution" in self.mistakes:  # -e v: the sliding part reversed too (a mistake)
                self.vx[i], self.vy[i], self.vz[i] = -e * vx, -e * vy, -e * vz
            else:  # F11: v = vT - e vN, vN = (v.n) n
                vn = dot3(vx, vy, vz, nx, ny, nz)
                nvx, nvy, nvz = vn * nx, vn * ny, vn * nz
                self.vx[i] = (vx - nvx) - e * nvx
                self.vy[i] = (vy - nvy) - e * nvy
                self.vz[i] = (vz - nvz) - e * nvz
        if "no-correction" in self.mistakes:
            return
        factor = 1.0 + self.correction_restitution(e)
        self.x[i] += factor * (-s * nx)
        self.y[i] += factor * (-s * ny)
        self.z[i] += factor * (-s * nz)

    def rows(self):
        """(name, x, y, z, vx, vy, vz) of each body in scene order."""
        return zip(self.names, self.x, self.y, self.z, self.vx, self.vy, self.vz)
