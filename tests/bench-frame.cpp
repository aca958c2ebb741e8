/* The luma that ct_frame_to_gray makes of a packed frame, the tracker's KLT
 * input for RGB-family caps, beside OpenCV's cvtColor on the same pixels in
 * the same process (the peer; its BT.601 weights are full range, ours the
 * limited range of ct_rgb_to_yuv, so only the time compares).
 * Usage: bench-frame [reps]   (default 200 per row and round, 3 rounds; each
 * row the fastest round) */
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>

#include <opencv2/imgproc.hpp>

#include "cornertrack/ct-tracker.h"

using clock_type = std::chrono::steady_clock;

template <typename F>
static double
ms_per_call (int reps, F f)
{
  auto t0 = clock_type::now ();
  for (int i = 0; i < reps; i++)
    f ();
  std::chrono::duration<double, std::milli> d = clock_type::now () - t0;
  return d.count () / reps;
}

int
main (int argc, char **argv)
{
  int reps = argc > 1 ? std::atoi (argv[1]) : 200;
  if (reps < 1) {
    std::fprintf (stderr, "bench-frame: reps must be at least 1\n");
    return 1;
  }
  const struct {
    ct_format format;
    int bpp, code;
    const char *name;
  } formats[] = {
    { CT_FORMAT_RGB, 3, cv::COLOR_RGB2GRAY, "RGB" },
    { CT_FORMAT_BGRX, 4, cv::COLOR_BGRA2GRAY, "BGRx" },
  };
  const int sizes[][2] = { { 768, 576 }, { 1920, 1080 } };
  std::printf ("ct_frame_to_gray beside cv::cvtColor, ms a frame, the "
      "fastest of 3 rounds of %d\n\n", reps);
  std::printf ("| size | format | ct_frame_to_gray | cvtColor | ratio |\n");
  std::printf ("|---|---|---|---|---|\n");
  for (const auto &sz : sizes)
    for (const auto &fm : formats) {
      int w = sz[0], h = sz[1];
      cv::Mat packed (h, w, CV_8UC (fm.bpp)), gray (h, w, CV_8UC1);
      cv::randu (packed, 0, 256);
      ct_frame f = { fm.format, w, h, { packed.data, NULL, NULL },
        { (int) packed.step, 0, 0 } };
      double ours = 1e9, peer = 1e9;
      for (int round = 0; round < 3; round++) {
        ours = std::min (ours, ms_per_call (reps, [&] {
              ct_frame_to_gray (&f, gray.data, w, NULL);
            }));
        peer = std::min (peer, ms_per_call (reps, [&] {
              cv::cvtColor (packed, gray, fm.code);
            }));
      }
      std::printf ("| %dx%d | %s | %.3f | %.3f | %.2f |\n", w, h, fm.name,
          ours, peer, ours / peer);
    }
  return 0;
}
