// SPDX-License-Identifier: MIT
// Jolt Physics (the official WebAssembly build, npm jolt-physics 1.1.2) as a solver of docs/solver-protocol.md:
//   node adapters/jolt/solve.mjs [--profile textbook|defaults] [--format csv|binary] [scene.json]
// reads the scene's JSON (the file, or standard input), runs it with Jolt and prints the trajectory: verify's CSV
// (docs/verify.md, "The CSV"), or with --format binary the states as little-endian float64, 8 per body per step
// (x, y, z, vx, vy, vz, angle, omega). Exit 3: a scene Jolt cannot express (the reason on standard error), 4: bad
// arguments.
//   node adapters/jolt/solve.mjs --serve
// answers requests for scene after scene in one process (serve() below), as the C++ adapter (jolt_engine.cpp) asks.
import { readFileSync, writeSync } from "node:fs";
import initJolt from "jolt-physics/wasm";  // the .wasm file beside it: no 2 MB of base64 to parse

// m: a particle (F10) is a sphere this small meeting the static objects moved back by it, as the other adapters do
// (adapters/profile.h kParticleRadius).
const kParticleRadius = 1e-3;
const LAYER_STATIC = 0, LAYER_MOVING = 1, LAYER_PARTICLE = 2;

function parseArguments(argv) {
  const options = { profile: "textbook", format: "csv", file: null, serve: false };
  for (let i = 0; i < argv.length; ++i) {
    const a = argv[i];
    if (a === "--profile" || a === "--format") options[a.slice(2)] = argv[++i];
    else if (a === "--serve") options.serve = true;
    else if (a.startsWith("--")) fail(4, `unknown option ${a}`);
    else options.file = a;
  }
  if (!["textbook", "defaults"].includes(options.profile)) fail(4, `unknown profile '${options.profile}'`);
  if (!["csv", "binary"].includes(options.format)) fail(4, `unknown format '${options.format}'`);
  return options;
}

function fail(code, message) {
  process.stderr.write(`solve.mjs: ${message}\n`);
  process.exit(code);
}

// Why Jolt cannot run the scene, or "" (the C++ adapter's supports() asks the same before starting node).
function unsupported(scene) {
  const particles = scene.bodies.filter((b) => b.radius === 0).length;
  const statics = scene.planes.length + scene.static_spheres.length + scene.triangles.length;
  if (particles > 0 && particles < scene.bodies.length && statics > 0)
    return "particles and spheres with static objects: the adapter moves the statics back for particles only";
  for (const b of scene.bodies)
    if (b.shape === "polygon" || (b.shape === "box" && scene.dimension !== 2)) return `'${b.name}': not a 2D box`;
  return "";
}

// The world: static, moving and particle layers; two particles never meet (docs/solver-protocol.md, contacts).
function makeWorld(Jolt, bodyCount) {
  const settings = new Jolt.JoltSettings();
  settings.mMaxBodies = bodyCount + 64;
  settings.mMaxBodyPairs = Math.max(65536, 64 * bodyCount);  // pairs whose bounding boxes overlap
  settings.mMaxContactConstraints = Math.max(10240, 16 * bodyCount);  // its temporary buffers: 10 MB in all
  const pairs = new Jolt.ObjectLayerPairFilterTable(3);
  pairs.EnableCollision(LAYER_STATIC, LAYER_MOVING);
  pairs.EnableCollision(LAYER_STATIC, LAYER_PARTICLE);
  pairs.EnableCollision(LAYER_MOVING, LAYER_MOVING);
  pairs.EnableCollision(LAYER_MOVING, LAYER_PARTICLE);
  const broad = new Jolt.BroadPhaseLayerInterfaceTable(3, 2);
  broad.MapObjectToBroadPhaseLayer(LAYER_STATIC, new Jolt.BroadPhaseLayer(0));
  broad.MapObjectToBroadPhaseLayer(LAYER_MOVING, new Jolt.BroadPhaseLayer(1));
  broad.MapObjectToBroadPhaseLayer(LAYER_PARTICLE, new Jolt.BroadPhaseLayer(1));
  settings.mObjectLayerPairFilter = pairs;
  settings.mBroadPhaseLayerInterface = broad;
  settings.mObjectVsBroadPhaseLayerFilter = new Jolt.ObjectVsBroadPhaseLayerFilterTable(broad, 2, pairs, 3);
  const jolt = new Jolt.JoltInterface(settings);  // it owns the three tables from here on
  Jolt.destroy(settings);
  return jolt;
}

// The textbook profile: Jolt set up as the course's scene (docs/profiles.md, "jolt"); defaults: as Jolt ships.
function configure(Jolt, system, textbook) {
  const s = system.GetPhysicsSettings();
  if (textbook) {
    s.mMinVelocityForRestitution = 0;  // ε at any approach speed, as F11 (Jolt: no bounce under 1 m/s)
    s.mAllowSleeping = false;          // the course never freezes a body
    s.mSpeculativeContactDistance = 1e-5; // a contact once the shapes touch, to 10 float ulps at 10 m, as F10
                                          // (Jolt: 0.02 m ahead; at 0 a touching ball is missed every other step)
    s.mPenetrationSlop = 0;            // push the whole depth out (Jolt: 0.02 m of overlap left)
    s.mBaumgarte = 1;                  // the position step removes the whole depth at once, as F12 moves by D
    s.mUseBodyPairContactCache = false; // find contacts anew each step (Jolt reuses a pair's last result while
                                        // the bodies moved under 1 mm: a resting ball sank 1 mm in 3 steps)
  }
  system.SetPhysicsSettings(s);
}

// Jolt's EMotionType / EActivation constants, looked up once.
function shapeOf(Jolt, b, dimension, textbook) {
  if (b.shape === "box") {
    const convex = textbook ? 0 : 0.05;  // Jolt's default convex radius rounds a box's corners by 5 cm
    const half = new Jolt.Vec3(b.size[0] / 2, b.size[1] / 2, 0.5);
    return new Jolt.BoxShapeSettings(half, Math.min(convex, b.size[0] / 2, b.size[1] / 2)).Create().Get();
  }
  return new Jolt.SphereShape(b.radius > 0 ? b.radius : kParticleRadius);
}

function massOverride(Jolt, creation, b) {
  creation.mOverrideMassProperties = Jolt.EOverrideMassProperties_MassAndInertiaProvided;
  const props = creation.mMassPropertiesOverride;
  props.mMass = b.mass;
  // F19: I_G about z for a box; a sphere's 2/5 m r^2 (it never turns in these scenes: no friction).
  const inertia = b.shape === "box" ? b.inertia : 0.4 * b.mass * Math.max(b.radius, kParticleRadius) ** 2;
  props.mInertia = Jolt.Mat44.prototype.sScale(inertia);
  props.mInertia.SetColumn4(3, new Jolt.Vec4(0, 0, 0, 1));
}

function addBody(Jolt, bodies, b, scene, textbook, restitution) {
  const shape = shapeOf(Jolt, b, scene.dimension, textbook);
  const p = b.position;
  const rotation = Jolt.Quat.prototype.sRotation(new Jolt.Vec3(0, 0, 1), b.angle ?? 0);
  const layer = b.radius === 0 ? LAYER_PARTICLE : LAYER_MOVING;
  const creation = new Jolt.BodyCreationSettings(shape, new Jolt.RVec3(p[0], p[1], p[2]), rotation,
                                                 Jolt.EMotionType_Dynamic, layer);
  massOverride(Jolt, creation, b);
  creation.mLinearVelocity = new Jolt.Vec3(b.velocity[0], b.velocity[1], b.velocity[2]);
  creation.mAngularVelocity = new Jolt.Vec3(0, 0, b.angular_velocity ?? 0);
  if (b.shape === "box") creation.mAllowedDOFs = Jolt.EAllowedDOFs_Plane2D;  // held to the x-y plane, as Bullet
  creation.mUserData = b.index;
  if (textbook) {
    creation.mFriction = 0;
    creation.mLinearDamping = 0;   // F7 is a force below (Jolt's default 0.05/s damps every body)
    creation.mAngularDamping = 0;
    creation.mMaxLinearVelocity = 1e30;  // Jolt clamps at 500 m/s
    creation.mMaxAngularVelocity = 1e30;
    creation.mApplyGyroscopicForce = false;
    creation.mAllowSleeping = false;
  } else {
    creation.mRestitution = restitution;  // combined by Jolt as max(e1, e2)
    if (b.damping > 0) creation.mLinearDamping = b.damping / b.mass;  // Jolt's v *= 1 - c dt, c = k/m
  }
  const body = bodies.CreateBody(creation);
  bodies.AddBody(body.GetID(), Jolt.EActivation_Activate);
  Jolt.destroy(creation);  // the body keeps its own reference to the shape
  return body;
}

function addStatic(Jolt, bodies, shape, index, restitution, textbook, at) {
  const creation = new Jolt.BodyCreationSettings(shape, new Jolt.RVec3(at[0], at[1], at[2]), Jolt.Quat.prototype.sIdentity(),
                                                 Jolt.EMotionType_Static, LAYER_STATIC);
  creation.mUserData = index;
  if (textbook) creation.mFriction = 0;
  else creation.mRestitution = restitution;
  const id = bodies.CreateAndAddBody(creation, Jolt.EActivation_DontActivate);
  Jolt.destroy(creation);
  return id;
}

const dot = (a, b) => a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
const moved = (a, n, d) => [a[0] - d * n[0], a[1] - d * n[1], a[2] - d * n[2]];

// Planes, static spheres and triangles; in a scene of particles moved back by kParticleRadius (planes and triangles
// along their normal, spheres shrunk), so that the small sphere's centre touches the true surface, as F10.
function addStatics(Jolt, bodies, scene, textbook, defaultsE) {
  const d = scene.bodies.some((b) => b.radius === 0) ? kParticleRadius : 0;
  let index = scene.bodies.length;
  for (const plane of scene.planes) {
    const n = plane.normal;
    const shape = new Jolt.PlaneShape(new Jolt.Plane(new Jolt.Vec3(n[0], n[1], n[2]), -(dot(n, plane.point) - d)),
                                      undefined, 100);
    addStatic(Jolt, bodies, shape, index++, defaultsE, textbook, [0, 0, 0]);
  }
  for (const sphere of scene.static_spheres)
    addStatic(Jolt, bodies, new Jolt.SphereShape(sphere.radius - d), index++, defaultsE, textbook, sphere.center);
  for (const tri of scene.triangles) {
    const [a, b, c] = tri.vertices.map((v) => new Jolt.Vec3(...moved(v, tri.normal, d)));
    addStatic(Jolt, bodies, oneTriangle(Jolt, a, b, c), index++, defaultsE, textbook, [0, 0, 0]);
  }
}

// A mesh of one triangle (the WebAssembly build has no TriangleShape).
function oneTriangle(Jolt, a, b, c) {
  const list = new Jolt.TriangleList();
  list.push_back(new Jolt.Triangle(a, b, c));
  return new Jolt.MeshShapeSettings(list, new Jolt.PhysicsMaterialList()).Create().Get();
}

// Object index of every name: bodies in order, then planes, static spheres, triangles (ObjectIds of profile.h).
function objectIndex(scene) {
  const names = new Map();
  const all = [...scene.bodies, ...scene.planes, ...scene.static_spheres, ...scene.triangles];
  all.forEach((o, i) => names.set(o.name, i));
  return names;
}

// F11, F14, F23, F27 with the scene's ε of each pair: Jolt's contact listener sets the pair's combined values.
function pairMaterials(scene) {
  const names = objectIndex(scene);
  const count = names.size;
  const table = new Map();
  for (const c of scene.contacts) {
    const a = names.get(c.body), b = names.get(c.other);
    const key = Math.min(a, b) * count + Math.max(a, b);
    if (a !== undefined && b !== undefined && !table.has(key)) table.set(key, c.restitution);  // the first entry
  }
  return (a, b) => table.get(Math.min(a, b) * count + Math.max(a, b)) ?? scene.default_material.restitution;
}

function listenForContacts(Jolt, system, scene) {
  const restitutionOf = pairMaterials(scene);
  const listener = new Jolt.ContactListenerJS();
  const set = (body1, body2, settingsPointer) => {
    const b1 = Jolt.wrapPointer(body1, Jolt.Body), b2 = Jolt.wrapPointer(body2, Jolt.Body);
    const settings = Jolt.wrapPointer(settingsPointer, Jolt.ContactSettings);
    settings.mCombinedRestitution = restitutionOf(b1.GetUserData(), b2.GetUserData());
    settings.mCombinedFriction = 0;
  };
  listener.OnContactAdded = (b1, b2, manifold, settings) => set(b1, b2, settings);
  listener.OnContactPersisted = (b1, b2, manifold, settings) => set(b1, b2, settings);
  listener.OnContactRemoved = () => {};
  listener.OnContactValidate = () => Jolt.ValidateResult_AcceptAllContactsForThisBodyPair;
  system.SetContactListener(listener);
  return listener;
}

const sub = (a, b) => [a[0] - b[0], a[1] - b[1], a[2] - b[2]];
const length = (a) => Math.sqrt(dot(a, a));

// The forces at t (F5 step 1), added to Jolt's accumulators for the next Step: F8 springs, F9 attractions, in the
// textbook profile F7 as the force -k v, and the point forces of boxes with their moments (F18).
function addForces(Jolt, bodies, ids, scene, states, t, textbook, index) {
  const force = scene.bodies.map(() => [0, 0, 0]);
  const push = (i, f, sign) => { for (let c = 0; c < 3; ++c) force[i][c] += sign * f[c]; };
  for (const s of scene.springs) {
    const i2 = index.get(s.bodies[s.bodies.length - 1]);
    const x1 = s.bodies.length === 2 ? states[index.get(s.bodies[0])].x : s.anchor;
    const d = sub(states[i2].x, x1), l = length(d);
    const f = d.map((c) => -s.k * (l - s.rest_length) * (c / l));  // F8 on x2
    push(i2, f, 1);
    if (s.bodies.length === 2) push(index.get(s.bodies[0]), f, -1);
  }
  for (const a of scene.attractions) {
    const i1 = index.get(a.bodies[0]), i2 = index.get(a.bodies[1]);
    const d = sub(states[i2].x, states[i1].x), l = length(d);
    const f = d.map((c) => (-a.G * scene.bodies[i1].mass * scene.bodies[i2].mass * c) / (l * l * l));  // F9 on x2
    push(i2, f, 1);
    push(i1, f, -1);
  }
  scene.bodies.forEach((b, i) => {
    if (textbook && b.damping > 0) push(i, states[i].v, -b.damping);  // F7
    if (force[i].some((c) => c !== 0)) {
      const f = new Jolt.Vec3(...force[i]);
      bodies.AddForce(ids[i], f, Jolt.EActivation_Activate);
      Jolt.destroy(f);  // a server runs scene after scene: nothing made each step is left on the heap
    }
    for (const pf of b.point_forces ?? []) {
      if (!(t < pf.until)) continue;
      const c = Math.cos(states[i].angle), s = Math.sin(states[i].angle);
      const turn = ([x, y]) => [c * x - s * y, s * x + c * y];
      const f = pf.frame === "body" ? turn(pf.force) : pf.force;
      const r = turn(pf.point), g = states[i].x;
      const force3 = new Jolt.Vec3(f[0], f[1], 0), at = new Jolt.RVec3(g[0] + r[0], g[1] + r[1], g[2]);
      bodies.AddForce(ids[i], force3, at, Jolt.EActivation_Activate);
      Jolt.destroy(force3);
      Jolt.destroy(at);
    }
  });
}

// Each body's state, its angle about z continued from the last (Jolt's rotation is a quaternion, within ±pi).
function readStates(joltBodies, previous, dt) {
  return joltBodies.map((body, i) => {
    const p = body.GetCenterOfMassPosition(), v = body.GetLinearVelocity();
    const q = body.GetRotation(), w = body.GetAngularVelocity().GetZ();
    let angle = 2 * Math.atan2(q.GetZ(), q.GetW());
    if (previous) {
      const expected = previous[i].angle + w * dt;
      angle += 2 * Math.PI * Math.round((expected - angle) / (2 * Math.PI));
    }
    return { x: [p.GetX(), p.GetY(), p.GetZ()], v: [v.GetX(), v.GetY(), v.GetZ()], angle, omega: w };
  });
}

function makeWriter(format, scene) {
  const n = scene.bodies.length;
  if (format === "binary") {
    const values = new Float64Array((scene.step_count + 1) * n * 8);
    let at = 0;
    return {
      row(k, s) {
        for (const b of s) {
          values[at] = b.x[0], values[at + 1] = b.x[1], values[at + 2] = b.x[2];
          values[at + 3] = b.v[0], values[at + 4] = b.v[1], values[at + 5] = b.v[2];
          values[at + 6] = b.angle, values[at + 7] = b.omega;
          at += 8;
        }
      },
      bytes() { return new Uint8Array(values.buffer); },
      end() { writeAll(this.bytes()); },
    };
  }
  const lines = ["t,body,x,y,z,vx,vy,vz,angle,omega"];
  const f = (x) => x.toPrecision(17);
  return {
    row(k, s) {
      const t = f(k * scene.dt);
      s.forEach((b, i) => lines.push([t, i, ...b.x.map(f), ...b.v.map(f), f(b.angle), f(b.omega)].join(",")));
      if (lines.length > 4096) { writeAll(Buffer.from(lines.join("\n") + "\n")); lines.length = 0; }
    },
    end() { writeAll(Buffer.from(lines.join("\n") + (lines.length ? "\n" : ""))); },
  };
}

function writeAll(bytes) {
  for (let off = 0; off < bytes.length;) {
    try { off += writeSync(1, bytes, off, Math.min(bytes.length - off, 1 << 20)); }
    catch (e) { if (e.code !== "EAGAIN") throw e; }
  }
}

// Runs `scene` (one unsupported() accepts) with Jolt and gives every state to `writer` (makeWriter). Every object
// made on Jolt's heap for it is destroyed before it returns, so that a server (--serve) runs any number of scenes in
// one WebAssembly instance.
function solve(Jolt, scene, profile, writer) {
  const textbook = profile === "textbook";
  const jolt = makeWorld(Jolt, scene.bodies.length);
  const system = jolt.GetPhysicsSystem(), bodies = system.GetBodyInterface();
  configure(Jolt, system, textbook);
  const gravity = new Jolt.Vec3(...scene.gravity);
  system.SetGravity(gravity);
  Jolt.destroy(gravity);
  const defaultsE = scene.default_material.restitution;
  const joltBodies = scene.bodies.map((b) => {
    const first = scene.contacts.find((c) => c.body === b.name || c.other === b.name);
    return addBody(Jolt, bodies, b, scene, textbook, first ? first.restitution : defaultsE);
  });
  const ids = joltBodies.map((b) => b.GetID());
  addStatics(Jolt, bodies, scene, textbook, 0);
  const listener = textbook ? listenForContacts(Jolt, system, scene) : null;
  system.OptimizeBroadPhase();
  const index = new Map(scene.bodies.map((b) => [b.name, b.index]));
  const forced = scene.springs.length > 0 || scene.attractions.length > 0 ||
                 scene.bodies.some((b) => (textbook && b.damping > 0) || (b.point_forces ?? []).length > 0);
  let states = readStates(joltBodies, null, scene.dt);
  writer.row(0, states);
  for (let k = 1; k <= scene.step_count; ++k) {
    if (forced) addForces(Jolt, bodies, ids, scene, states, (k - 1) * scene.dt, textbook, index);
    jolt.Step(scene.dt, 1);  // one dt, one collision step
    states = readStates(joltBodies, states, scene.dt);
    writer.row(k, states);
  }
  Jolt.destroy(jolt);  // the physics system with its bodies, and the layer tables it was given
  if (listener) Jolt.destroy(listener);
}

// One scene from the command line, its trajectory on standard output.
async function solveOnce(options) {
  const scene = JSON.parse(readFileSync(options.file ?? 0, "utf8"));
  const why = unsupported(scene);
  if (why) fail(3, why);
  const Jolt = await initJolt();
  const writer = makeWriter(options.format, scene);
  solve(Jolt, scene, options.profile, writer);
  writer.end();
}

// --serve: one WebAssembly instance for many scenes, so that node's start, the module's load and V8's warm-up are
// paid once (ServerProcess in adapters/jolt/node_process.cpp is the other side). A request on standard input is the line
// "<profile> <n>\n" and n bytes of scene JSON; the answer on standard output is "ok <n>\n" and the n bytes of the
// binary trajectory, or "unsupported <n>\n" or "error <n>\n" and n bytes of message. After an error, or once
// Jolt's heap has grown kRetireBytes past its size after the first scene, it answers "... retiring" on the line
// and exits: the next request goes to a new server.
const kRetireBytes = 256 * 1024 * 1024;

async function serve() {
  const Jolt = await initJolt();
  const heapUsed = () => Jolt.JoltInterface.prototype.sGetTotalMemory() - Jolt.JoltInterface.prototype.sGetFreeMemory();
  let firstUsed = null;
  let pending = Buffer.alloc(0);
  const answer = (status, bytes, retiring) => {
    writeAll(Buffer.from(`${status} ${bytes.length}${retiring ? " retiring" : ""}\n`, "ascii"));
    writeAll(bytes);
    if (retiring) process.exit(0);
  };
  const handle = (profile, json) => {
    try {
      const scene = JSON.parse(json);
      if (!["textbook", "defaults"].includes(profile)) throw new Error(`unknown profile '${profile}'`);
      const why = unsupported(scene);
      if (why) return answer("unsupported", Buffer.from(why), false);
      const writer = makeWriter("binary", scene);
      solve(Jolt, scene, profile, writer);
      firstUsed ??= heapUsed();
      answer("ok", writer.bytes(), heapUsed() - firstUsed > kRetireBytes);
    } catch (e) {
      answer("error", Buffer.from(String(e?.stack ?? e)), true);  // Jolt's instance may be broken: start anew
    }
  };
  process.stdin.on("data", (chunk) => {
    pending = pending.length ? Buffer.concat([pending, chunk]) : chunk;
    for (;;) {
      const eol = pending.indexOf(10);
      if (eol < 0) return;
      const [profile, size, extra] = pending.subarray(0, eol).toString("ascii").split(" ");
      const length = Number(size);
      if (extra !== undefined || !Number.isSafeInteger(length) || length < 0)
        return answer("error", Buffer.from(`bad request line '${pending.subarray(0, eol)}'`), true);
      if (pending.length < eol + 1 + length) return;
      const json = pending.subarray(eol + 1, eol + 1 + length).toString("utf8");
      pending = pending.subarray(eol + 1 + length);
      handle(profile, json);
    }
  });
  process.stdin.on("end", () => process.exit(0));
}

const options = parseArguments(process.argv.slice(2));
if (options.serve) await serve();
else await solveOnce(options);
