/* The objects' height against their foot row, for telling one object cut
 * in two pieces from two objects at two depths. */
#include "ct-heights.h"

#include <algorithm>

/* Objects kept: at PETS's 5-8 objects a frame, the last 500 frames or so,
 * MOG2's own history. */
#define SEEN 4096
#define BANDS 8
/* Fewer than this many objects in an eighth, and its median is noise. */
#define BAND_MIN 5
/* The share of the medians' variance the line must explain. At half,
 * the line held on ADL-Rundle-6's fragments of people as much as on whole
 * ones, and refused whole ones (docs/parameters.md, "Pieces stacked one
 * above another"). */
#define EXPLAINED 0.9

void
ct_heights_reset (ct_heights &h)
{
  h.seen.clear ();
  h.next = 0;
  h.holds = false;
}

void
ct_heights_add (ct_heights &h, const cv::Rect &box)
{
  cv::Point2f p ((float) (box.y + box.height), (float) box.height);
  if (h.seen.size () < SEEN) {
    h.seen.push_back (p);
    return;
  }
  h.seen[h.next] = p;
  h.next = (h.next + 1) % SEEN;
}

void
ct_heights_fit (ct_heights &h)
{
  h.holds = false;
  size_t n = h.seen.size ();
  if (n < BANDS * BAND_MIN)
    return;
  h.sorted.assign (h.seen.begin (), h.seen.end ());
  std::sort (h.sorted.begin (), h.sorted.end (),
      [] (const cv::Point2f &a, const cv::Point2f &b) { return a.x < b.x; });
  double xs[BANDS], ys[BANDS], mx = 0.0, my = 0.0;
  for (int b = 0; b < BANDS; b++) {
    size_t lo = n * b / BANDS, hi = n * (b + 1) / BANDS;
    h.band.clear ();
    for (size_t i = lo; i < hi; i++)
      h.band.push_back (h.sorted[i].y);
    size_t mid = h.band.size () / 2;
    std::nth_element (h.band.begin (), h.band.begin () + mid, h.band.end ());
    xs[b] = h.sorted[(lo + hi) / 2].x;
    ys[b] = h.band[mid];
    mx += xs[b] / BANDS;
    my += ys[b] / BANDS;
  }
  double sxx = 0.0, sxy = 0.0, syy = 0.0;
  for (int b = 0; b < BANDS; b++) {
    sxx += (xs[b] - mx) * (xs[b] - mx);
    sxy += (xs[b] - mx) * (ys[b] - my);
    syy += (ys[b] - my) * (ys[b] - my);
  }
  if (sxx <= 0.0 || syy <= 0.0 || sxy <= 0.0)
    return;
  h.slope = sxy / sxx;
  h.intercept = my - h.slope * mx;
  h.holds = sxy * sxy / (sxx * syy) > EXPLAINED;
}

bool
ct_heights_one_object (const ct_heights &h, const cv::Rect &box)
{
  if (!h.holds)
    return true;
  double one = h.slope * (box.y + box.height) + h.intercept;
  return box.height < 1.5 * one;
}
