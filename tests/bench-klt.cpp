/* The KLT shim's cost beside the same OpenCV calls made directly, in the same
 * process on the same frames: its overhead is the ratio. Not the project's
 * C++: a peer for measurement, as the issue asks.
 * Usage: bench-klt [frames]   (default 40 per size and round) */
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <vector>

#include <opencv2/imgproc.hpp>
#include <opencv2/video/tracking.hpp>

#include "ct-klt.h"
#include "scene.h"

using clock_type = std::chrono::steady_clock;

static std::vector<cv::Mat>
make_frames (int w, int h, int n)
{
  std::vector<cv::Mat> frames;
  for (int t = 0; t < n; t++) {
    cv::Mat m (h, w, CV_8UC1);
    float dx = 0.7f * t, dy = 0.3f * t;
    for (int y = 0; y < h; y++) {
      uint8_t *row = m.ptr<uint8_t> (y);
      for (int x = 0; x < w; x++) {
        float n1 = scene_noise (3, x - dx, y - dy, 7.0f);
        float n2 = scene_noise (4, x - dx, y - dy, 3.0f);
        row[x] = (uint8_t) (20.0f + 215.0f * (0.6f * n1 + 0.4f * n2));
      }
    }
    frames.push_back (m);
  }
  return frames;
}

/* The shim's steps, written against OpenCV directly. */
struct direct {
  ct_klt_params p;
  std::vector<cv::Mat> prev, cur;
  std::vector<cv::Point2f> pts, next, back, corners;
  std::vector<uchar> st, bst;
  std::vector<float> err, berr;
  cv::Mat mask;

  void run (const cv::Mat &img)
  {
    cv::Size win (p.window_size, p.window_size);
    cv::buildOpticalFlowPyramid (img, cur, win, p.pyramid_levels, true);
    if (!pts.empty ()) {
      cv::TermCriteria crit (cv::TermCriteria::COUNT | cv::TermCriteria::EPS,
          p.max_iterations, p.epsilon);
      cv::calcOpticalFlowPyrLK (prev, cur, pts, next, st, err, win,
          p.pyramid_levels, crit, 0, p.min_eigen);
      back = pts;
      cv::calcOpticalFlowPyrLK (cur, prev, next, back, bst, berr, win,
          p.pyramid_levels, crit, cv::OPTFLOW_USE_INITIAL_FLOW, p.min_eigen);
      size_t k = 0;
      for (size_t i = 0; i < pts.size (); i++)
        if (st[i] && bst[i] && err[i] <= p.max_residual
            && cv::norm (back[i] - pts[i]) <= p.fb_threshold
            && next[i].x >= 0 && next[i].y >= 0 && next[i].x <= img.cols - 1
            && next[i].y <= img.rows - 1)
          pts[k++] = next[i];
      pts.resize (k);
    }
    int budget = p.max_features - (int) pts.size ();
    if (budget > 0) {
      mask.create (img.size (), CV_8UC1);
      mask.setTo (255);
      int radius = (int) std::ceil (p.min_distance);
      for (const cv::Point2f &q : pts)
        cv::circle (mask, cv::Point ((int) std::lround (q.x),
                (int) std::lround (q.y)), radius, cv::Scalar (0), -1);
      cv::goodFeaturesToTrack (img, corners, budget, p.quality_level,
          p.min_distance, mask, 3, false, 0.04);
      pts.insert (pts.end (), corners.begin (), corners.end ());
    }
    std::swap (prev, cur);
  }
};

/* Runs both on every frame in turn, so that each meets the same cache and
 * the same load on the other core; frame 0 (first detection) is not timed. */
static void
time_both (const std::vector<cv::Mat> &frames, const ct_klt_params &p,
    double *shim_ms, double *direct_ms)
{
  ct_klt *klt = nullptr;
  if (ct_klt_new (&p, &klt, nullptr) != CT_OK)
    std::exit (1);
  direct d;
  d.p = p;
  double shim = 0, dir = 0;
  for (size_t t = 0; t < frames.size (); t++) {
    const cv::Mat &m = frames[t];
    ct_gray_view v = { m.data, m.cols, m.rows, (int) m.step };
    bool shim_first = t % 2 == 0;
    for (int k = 0; k < 2; k++) {
      auto a = clock_type::now ();
      if ((k == 0) == shim_first) {
        if (ct_klt_process (klt, &v, nullptr, 0, nullptr) != CT_OK)
          std::exit (1);
      } else {
        d.run (m);
      }
      double ms = std::chrono::duration<double, std::milli> (
          clock_type::now () - a).count ();
      if (t > 0)
        ((k == 0) == shim_first ? shim : dir) += ms;
    }
  }
  ct_klt_free (klt);
  *shim_ms = shim / (frames.size () - 1);
  *direct_ms = dir / (frames.size () - 1);
}

int
main (int argc, char **argv)
{
  int n = argc > 1 ? std::atoi (argv[1]) : 40;
  if (n < 3)
    return 2;
  ct_klt_params p;
  ct_klt_params_init (&p);
  p.max_features = 500;
  std::printf ("KLT shim vs direct OpenCV, 500 features, %d frames, "
      "interleaved frame by frame, median of 5 rounds\n\n", n);
  std::printf ("| size | shim ms/frame | direct ms/frame | shim / direct |\n");
  std::printf ("|---|---|---|---|\n");
  int sizes[3][2] = { { 352, 288 }, { 768, 576 }, { 1920, 1080 } };
  for (auto &sz : sizes) {
    std::vector<cv::Mat> frames = make_frames (sz[0], sz[1], n);
    std::vector<double> shim, dir;
    for (int round = 0; round < 5; round++) {
      double a, b;
      time_both (frames, p, &a, &b);
      shim.push_back (a);
      dir.push_back (b);
    }
    std::sort (shim.begin (), shim.end ());
    std::sort (dir.begin (), dir.end ());
    std::printf ("| %dx%d | %.2f | %.2f | %.3f |\n", sz[0], sz[1], shim[2],
        dir[2], shim[2] / dir[2]);
  }
  return 0;
}
