// SPDX-License-Identifier: MIT
// A student's solver for the scene bounce_e08, written from the course and nothing else: the example of the
// docs/verify.md. It prints the trajectory CSV that `crosscheck verify` grades:
//   bounce_solver > mine.csv
//   crosscheck verify --scene bounce_e08 --trajectory mine.csv
// `--bug new-velocity` moves the position with the new velocity (x += v_new dt) instead of F4's old one, and
// `--bug no-correction` forgets F12, `--bug no-radius` tests the centre against the plane (F10 without r),
// `--bug e-for-one-plus-e` corrects by e times the depth instead of (1 + e): classic mistakes verify must catch and
// name (Verify.*, VerifyMistakes.*).
#include <cstdio>
#include <cstring>

int main(int argc, char** argv) {
  const char* bug = argc == 3 && std::strcmp(argv[1], "--bug") == 0 ? argv[2] : "";
  auto has = [bug](const char* name) { return std::strcmp(bug, name) == 0; };
  const double g = -9.81, dt = 0.001, e = 0.8, r = 0.5;  // the scene file's values
  const int steps = 10000;                               // duration 10 s
  double y = 10.5, v = 0.0;                              // centre of the ball, m and m/s
  std::printf("t,body,x,y,vx,vy\n");
  for (int k = 0; k <= steps; ++k) {
    std::printf("%.17g,ball,0,%.17g,0,%.17g\n", k * dt, y, v);
    // F4, explicit Euler: the position moves with the velocity at the start of the step.
    const double vOld = v;
    v += g * dt;
    y += (has("new-velocity") ? v : vOld) * dt;
    // F10: the ball's bottom is behind the ground plane y = 0 at t + dt.
    const double s = has("no-radius") ? y : y - r;
    if (s < 0.0) {
      if (v < 0.0) v = -e * v;                                                      // F11: v_N reversed, scaled by e
      if (!has("no-correction")) y -= (has("e-for-one-plus-e") ? e : 1.0 + e) * s;  // F12: x += (1 + e)(H - x)
    }
  }
  return 0;
}
