// SPDX-License-Identifier: MIT
// A student's solver for the scene bounce_e08, written from the course and nothing else: the example of the
// docs/verify.md. It prints the trajectory CSV that `crosscheck verify` grades:
//   bounce_solver > mine.csv
//   crosscheck verify --scene bounce_e08 --trajectory mine.csv
// `--bug new-velocity` moves the position with the new velocity (x += v_new dt) instead of F4's old one, and
// `--bug no-correction` forgets F12: the two classic mistakes verify must catch and name.
#include <cstdio>
#include <cstring>

int main(int argc, char** argv) {
  const char* bug = argc == 3 && std::strcmp(argv[1], "--bug") == 0 ? argv[2] : "";
  const double g = -9.81, dt = 0.001, e = 0.8, r = 0.5;  // the scene file's values
  const int steps = 10000;                               // duration 10 s
  double y = 10.5, v = 0.0;                              // centre of the ball, m and m/s
  std::printf("t,body,x,y,vx,vy\n");
  for (int k = 0; k <= steps; ++k) {
    std::printf("%.17g,ball,0,%.17g,0,%.17g\n", k * dt, y, v);
    // F4, explicit Euler: the position moves with the velocity at the start of the step.
    const double vOld = v;
    v += g * dt;
    y += (std::strcmp(bug, "new-velocity") == 0 ? v : vOld) * dt;
    // F10: the ball's bottom is behind the ground plane y = 0 at t + dt.
    const double s = y - r;
    if (s < 0.0) {
      if (v < 0.0) v = -e * v;                                         // F11: v_N reversed, scaled by e
      if (std::strcmp(bug, "no-correction") != 0) y -= (1.0 + e) * s;  // F12: x += (1 + e)(H - x)
    }
  }
  return 0;
}
