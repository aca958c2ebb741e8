/* How tall an object standing at a given row is, learnt from the
 * detector's own objects. Private to the motion detector (C++). */
#ifndef CT_HEIGHTS_H
#define CT_HEIGHTS_H

#include <vector>

#include <opencv2/core.hpp>

/* A camera that looks at objects on flat ground shows them taller the
 * lower their feet stand in the image: the height is linear in the foot's
 * row (Hoiem, Efros and Hebert, CVPR 2006). The line is fitted to the
 * median height of each eighth of the objects seen lately, ordered by
 * foot row, so that fragments and groups, fewer than the whole objects,
 * do not set it. */
struct ct_heights {
  std::vector<cv::Point2f> seen;  /* (foot row, height), a ring */
  size_t next = 0;
  bool holds = false;             /* the line explains the medians */
  double slope = 0.0, intercept = 0.0;
  std::vector<cv::Point2f> sorted;
  std::vector<float> band;
};

void ct_heights_reset (ct_heights &h);

/* Adds one object's box, in the label image's pixels. */
void ct_heights_add (ct_heights &h, const cv::Rect &box);

/* Fits the line to what was added; it holds when each eighth has enough
 * objects, its slope is positive, and it explains 90% of the
 * medians' variance. */
void ct_heights_fit (ct_heights &h);

/* Whether a box could be one object: always, when the line does not
 * hold; else when it is less than halfway from one object's height at
 * its foot row to two objects'. */
bool ct_heights_one_object (const ct_heights &h, const cv::Rect &box);

#endif
