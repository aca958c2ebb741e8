/* Splitting a blob of people walking side by side. Background subtraction
 * merges objects that touch into one component; W4 (Haritaoglu, Harwood
 * and Davis, PAMI 2000) parts such a silhouette by its vertical projection,
 * whose peaks are the people and whose valleys lie between them. */
#include "ct-groups.h"

#include <algorithm>
#include <cmath>

#include <opencv2/imgproc.hpp>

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

static cv::Rect
component_box (const cv::Mat &stats, int i)
{
  return cv::Rect (stats.at<int> (i, cv::CC_STAT_LEFT),
      stats.at<int> (i, cv::CC_STAT_TOP),
      stats.at<int> (i, cv::CC_STAT_WIDTH),
      stats.at<int> (i, cv::CC_STAT_HEIGHT));
}

static int
root_of (std::vector<int> &parent, int i)
{
  while (parent[i] != i)
    i = parent[i] = parent[parent[i]];
  return i;
}

static bool
stacked (const cv::Rect &a, const cv::Rect &b, double gap)
{
  int overlap = std::min (a.x + a.width, b.x + b.width) - std::max (a.x, b.x);
  if (2 * overlap < std::min (a.width, b.width))
    return false;
  int apart = std::max (a.y, b.y) - std::min (a.y + a.height, b.y + b.height);
  return apart < gap * std::min (a.height, b.height);
}

void
ct_stack_blobs (cv::Mat &labels, const cv::Mat &stats, int n, double gap,
    const ct_heights &heights, ct_groups_scratch &s,
    std::vector<ct_blob> &blobs)
{
  blobs.clear ();
  s.parent.resize ((size_t) std::max (n, 1));
  s.order.clear ();
  s.stack_box.resize ((size_t) std::max (n, 1));
  for (int i = 1; i < n; i++) {
    s.parent[i] = i;
    s.order.push_back (i);
    s.stack_box[i] = component_box (stats, i);
  }
  if (gap > 0.0) {
    /* By left edge, so that each component meets only those that begin
     * within its columns. */
    std::sort (s.order.begin (), s.order.end (), [&] (int a, int b) {
          return stats.at<int> (a, cv::CC_STAT_LEFT)
              < stats.at<int> (b, cv::CC_STAT_LEFT);
        });
    for (size_t k = 0; k < s.order.size (); k++) {
      cv::Rect a = component_box (stats, s.order[k]);
      for (size_t j = k + 1; j < s.order.size (); j++) {
        cv::Rect b = component_box (stats, s.order[j]);
        if (b.x >= a.x + a.width)
          break;
        if (!stacked (a, b, gap))
          continue;
        /* The heights judge the two stacks whole: pieces that pass two by
         * two can still add up to two objects. */
        int ra = root_of (s.parent, s.order[k]);
        int rb = root_of (s.parent, s.order[j]);
        cv::Rect whole = s.stack_box[ra] | s.stack_box[rb];
        if (ra != rb && ct_heights_one_object (heights, whole)) {
          s.parent[std::max (ra, rb)] = std::min (ra, rb);
          s.stack_box[std::min (ra, rb)] = whole;
        }
      }
    }
  }
  /* A root has the lowest label of its stack, so it comes first. */
  std::vector<int> &slot = s.slot;
  slot.assign ((size_t) std::max (n, 1), -1);
  for (int i = 1; i < n; i++) {
    int r = root_of (s.parent, i);
    cv::Rect box = component_box (stats, i);
    int cells = stats.at<int> (i, cv::CC_STAT_AREA);
    if (r == i) {
      slot[i] = (int) blobs.size ();
      blobs.push_back ({ i, box, cells });
      continue;
    }
    ct_blob &b = blobs[(size_t) slot[r]];
    b.box |= box;
    b.cells += cells;
    for (int y = box.y; y < box.y + box.height; y++) {
      int *row = labels.ptr<int> (y);
      for (int x = box.x; x < box.x + box.width; x++)
        if (row[x] == i)
          row[x] = r;
    }
  }
}
