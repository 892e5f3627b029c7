// SPDX-License-Identifier: MIT
// The one-line settings() of the Bullet profiles (spheres and particles; 2D boxes and polygons, F17–F23).
#pragma once

namespace pba::adapters {

/// m: the textbook's collision margin of boxes and polygon prisms (the margin study is in kTextbookSettings).
inline constexpr double kTextbookMargin = 0.001;

/// settings() of "bullet".
inline constexpr const char* kTextbookSettings =
    "stepSimulation(dt,1,dt), asserted to return 1; btDiscreteDynamicsWorld + btDbvtBroadphase + "
    "btCollisionDispatcher(btDefaultCollisionConfiguration) + btSequentialImpulseConstraintSolver (10 iterations); "
    "btSphereShape, btStaticPlaneShape(n, n.p); static sphere = mass-0 btRigidBody with btSphereShape; triangle = "
    "mass-0 btRigidBody with a btBvhTriangleMeshShape over a one-triangle btTriangleMesh (a,b,c; Bullet's "
    "sphere-triangle test is two-sided); particle = 1 mm sphere against planes and triangles moved back 1 mm and "
    "static spheres shrunk 1 mm (contact at its centre; it meets a dynamic sphere at r + 1 mm); "
    "contactProcessingThreshold=0 on every object (no speculative contacts); splitImpulse=on, "
    "splitImpulsePenetrationThreshold=0; restitutionVelocityThreshold=0; restitution and friction: one value per "
    "object, solved so that each touching pair's product (Bullet's rule) is the scene's value (sqrt(e) per body "
    "when every pair has e), scenes with no such values refused; deactivation disabled; F7 as "
    "applyCentralForce(-k v) before each step; F8 springs and F9 attraction (corrected) as applyCentralForce from "
    "the positions at the start of each step; no motion states, state from getWorldTransform; btScalar=double"
    "; boxes and polygons (2D scenes of boxes and polygons only: no spheres, particles or triangles with them): "
    "btRigidBody with setLinearFactor(1,1,0) and setAngularFactor(0,0,1), started at the scene's G and angle about "
    "z; box = btBoxShape(l/2,h/2,d/2), polygon = btConvexHullShape of its outline at z=+-d/2, depth d=1 m; "
    "collision margin 0.001 m, by measurement: on box_drop_tilted (dt 1/240) margins 0.04, 0.01 and 0.001 m gave "
    "the same impact (omega -9.2873 rad/s, vy 1.6725 m/s; F23: -9.2471, 1.6768), because btBoxShape keeps its "
    "margin inside its extents and its plane and box-box contacts use its sharp outer corners, but a hull adds its "
    "margin outside as a rounding, and on polygon_drop the first-impact omega was off F23 by +3.9/+1.9/+0.3 % "
    "(triangle) and -5.4/-0.8/+0.5 % (hexagon) at 0.04/0.01/0.001 m; hull outline shrunk by the margin (each side "
    "moved in) and its depth by twice it, so its outer faces are the scene's outline; inertia for the scene's mass "
    "and uniform density: I_z = F19 (box m(l^2+h^2)/12, polygon by the triangle fan about G), I_x and I_y = the "
    "outline's second moments + m d^2/12 (not calculateLocalInertia, which uses the AABB); gyroscopic term off "
    "(BT_ENABLE_GYROSCOPIC_FORCE_IMPLICIT_BODY cleared: none about a principal axis, it only added round-off to "
    "omega); setPlaneConvexMultipointIterations(3,3) and setConvexConvexMultipointIterations(3,3) (by default a "
    "convex-plane pair adds one contact per step, and a box landing flat bounced from one corner: apex 1.67 m "
    "instead of 2.48 m); point force as applyForce(F, R p) before each step k with until > k dt (F turned by R if "
    "in body axes; R p in world axes from G, not a world point); angle = running sum of each step's change of "
    "atan2(R10,R00) wrapped to (-pi,pi] (unwrapped); position and velocity z = 0, omega = the z component";
/// settings() of "bullet-defaults".
inline constexpr const char* kDefaultsSettings =
    "stepSimulation(dt,1,dt), asserted to return 1; same world, solver and shapes as 'bullet'; "
    "contactProcessingThreshold=BT_LARGE_FLOAT (default: speculative contacts); splitImpulse=on, "
    "splitImpulsePenetrationThreshold=-0.04 (default: Baumgarte 0.2 below 4 cm); restitutionVelocityThreshold=0.2 "
    "m/s (default); restitution: one value per object as in 'bullet' (product rule); friction 0.5 per object "
    "(default, scene mu ignored); sleeping on (default: 2 s below 0.8 m/s); F7 as setDamping(1-exp(-k/m), 0) "
    "(Bullet's v *= (1-d)^dt, i.e. exp(-k dt/m) per step); F8 and F9 as in 'bullet' (Bullet has neither); no "
    "motion states, state from getWorldTransform; "
    "btScalar=double"
    "; boxes and polygons as in 'bullet' (planar factors, shapes of depth 1 m, F19 inertia, point forces, "
    "unwrapped angle) but with Bullet's default margin 0.04 m (CONVEX_DISTANCE_MARGIN; the hull is shrunk by it, so "
    "polygon corners are rounded by 4 cm), one new contact per convex-plane or hull pair and step, and the "
    "gyroscopic term on (defaults)";

/// settings() suffix of a Bullet engine built with WallShape::Boxes (bench only).
inline constexpr const char* kBoxWallsSettings =
    "walls as users build them: each plane a mass-0 btRigidBody with a btBoxShape 1 m thick behind the plane (its "
    "margin inside the extents, so its inner face is the plane), reaching 1 m past the bodies' bounding box";

}  // namespace pba::adapters
