/* Objects side by side in one foreground blob, told apart by the valley
 * between them in the blob's column profile. Private to the motion
 * detector (C++, as it reads OpenCV's label image). */
#ifndef CT_GROUPS_H
#define CT_GROUPS_H

#include <vector>

#include <opencv2/core.hpp>

struct ct_blob_part {
  cv::Rect box;  /* in the label image's pixels */
  int cells;     /* the part's pixels of the blob */
};

/* Kept by the caller so that a frame's splits allocate nothing once their
 * sizes have been seen. */
struct ct_groups_scratch {
  std::vector<int> counts;
  std::vector<float> smooth, left_max;
  std::vector<std::pair<int, int>> ranges;
};

/* Appends to parts the pieces of blob `label` (box: its bounding box in
 * labels, cells: its pixels): the blob is cut at the deepest column below
 * `valley` times the lower of the profile's peaks on either side, and each
 * piece again, until no valley is that deep. valley 0 keeps the blob
 * whole. */
void ct_split_blob (const cv::Mat &labels, int label, const cv::Rect &box,
    int cells, double valley, ct_groups_scratch &s,
    std::vector<ct_blob_part> &parts);

#endif
