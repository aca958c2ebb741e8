/* Splitting a blob of people walking side by side. Background subtraction
 * merges objects that touch into one component; W4 (Haritaoglu, Harwood
 * and Davis, PAMI 2000) parts such a silhouette by its vertical projection,
 * whose peaks are the people and whose valleys lie between them. */
#include "ct-groups.h"

#include <algorithm>
#include <cmath>

/* No piece narrower than this many columns: a cut nearer the edge parts
 * an arm or a leg from its body. */
#define MIN_PIECE 3

/* The column profile over [a, b), averaged over an eighth of the range so
 * that a swinging limb does not make a valley; outside the range counts
 * as empty. */
static void
smooth_range (ct_groups_scratch &s, int a, int b)
{
  int n = b - a;
  int k = std::max (1, (int) std::lround (n / 8.0)) | 1, half = k / 2;
  for (int x = a; x < b; x++) {
    int sum = 0;
    for (int j = std::max (a, x - half); j <= std::min (b - 1, x + half); j++)
      sum += s.counts[j];
    s.smooth[x] = (float) sum / (float) k;
  }
}

/* The deepest cut of [a, b) below valley times the lower peak beside it,
 * or -1. */
static int
deepest_cut (ct_groups_scratch &s, int a, int b, double valley)
{
  float run = 0.0f;
  for (int x = a; x < b; x++)
    s.left_max[x] = run = std::max (run, s.smooth[x]);
  int cut = -1;
  float best = (float) valley, right = 0.0f;
  for (int c = b - 1; c >= a + MIN_PIECE; c--) {
    right = std::max (right, s.smooth[c]);
    if (c > b - MIN_PIECE - 1)
      continue;
    float peak = std::min (s.left_max[c - 1], right);
    if (peak <= 0.0f)
      continue;
    float depth = s.smooth[c] / peak;
    /* <= keeps the leftmost of equal cuts, as the scan runs right to left. */
    if (depth < (float) valley && depth <= best) {
      best = depth;
      cut = c;
    }
  }
  return cut;
}

/* The piece [a, b) as a part: its own box, found by a scan of its rows
 * unless it is the whole blob, whose box and pixels the caller knows. */
static void
emit (const cv::Mat &labels, int label, const cv::Rect &box, int cells_all,
    const ct_groups_scratch &s, int a, int b, std::vector<ct_blob_part> &parts)
{
  if (a == 0 && b == box.width) {
    parts.push_back ({ box, cells_all });
    return;
  }
  int x0 = a, x1 = b - 1, cells = 0;
  while (x0 <= x1 && s.counts[x0] == 0)
    x0++;
  while (x1 >= x0 && s.counts[x1] == 0)
    x1--;
  for (int x = x0; x <= x1; x++)
    cells += s.counts[x];
  if (cells == 0)
    return;
  int y0 = -1, y1 = -1;
  for (int y = 0; y < box.height; y++) {
    const int *row = labels.ptr<int> (box.y + y) + box.x;
    for (int x = x0; x <= x1; x++)
      if (row[x] == label) {
        if (y0 < 0)
          y0 = y;
        y1 = y;
        break;
      }
  }
  parts.push_back ({ cv::Rect (box.x + x0, box.y + y0, x1 - x0 + 1,
          y1 - y0 + 1), cells });
}

void
ct_split_blob (const cv::Mat &labels, int label, const cv::Rect &box,
    int cells, double valley, ct_groups_scratch &s,
    std::vector<ct_blob_part> &parts)
{
  if (valley <= 0.0) {
    parts.push_back ({ box, cells });
    return;
  }
  int w = box.width;
  s.counts.assign ((size_t) w, 0);
  s.smooth.resize ((size_t) w);
  s.left_max.resize ((size_t) w);
  for (int y = 0; y < box.height; y++) {
    const int *row = labels.ptr<int> (box.y + y) + box.x;
    for (int x = 0; x < w; x++)
      s.counts[x] += row[x] == label;
  }
  s.ranges.clear ();
  s.ranges.emplace_back (0, w);
  while (!s.ranges.empty ()) {
    auto [a, b] = s.ranges.back ();
    s.ranges.pop_back ();
    int cut = -1;
    if (b - a >= 2 * MIN_PIECE + 1) {
      smooth_range (s, a, b);
      cut = deepest_cut (s, a, b, valley);
    }
    if (cut < 0) {
      emit (labels, label, box, cells, s, a, b, parts);
      continue;
    }
    /* The right piece is pushed first so that pieces come out left to
     * right. */
    s.ranges.emplace_back (cut, b);
    s.ranges.emplace_back (a, cut);
  }
}
