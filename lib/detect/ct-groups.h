/* Objects side by side in one foreground blob, told apart by the valley
 * between them in the blob's column profile. Private to the motion
 * detector (C++, as it reads OpenCV's label image). */
#ifndef CT_GROUPS_H
#define CT_GROUPS_H

#include <vector>

#include <opencv2/core.hpp>

#include "ct-heights.h"

struct ct_blob_part {
  cv::Rect box;  /* in the label image's pixels */
  int cells;     /* the part's pixels of the blob */
};

/* A foreground object before its split: one connected component, or
 * several stacked one above another. */
struct ct_blob {
  int label;     /* its pixels' value in the label image */
  cv::Rect box;
  int cells;
};

/* Kept by the caller so that a frame's splits allocate nothing once their
 * sizes have been seen. */
struct ct_groups_scratch {
  std::vector<int> counts;
  std::vector<float> smooth, left_max;
  std::vector<std::pair<int, int>> ranges;
  std::vector<int> parent, order, slot;
  std::vector<cv::Rect> stack_box;  /* each stack's box, at its root */
};

/* The n - 1 components of labels (stats as connectedComponentsWithStats
 * gives them) as blobs, those stacked one above another merged: two
 * components whose columns overlap by half the narrower one's width and
 * whose rows are less than `gap` times the shorter one's height apart are
 * one object (a walker cut at the waist, a head apart from its legs),
 * unless the two stacks they belong to are together too tall for one
 * object where they stand (heights: a near walker just below a far
 * one). The merged components take their first member's label in labels.
 * gap 0 merges nothing. */
void ct_stack_blobs (cv::Mat &labels, const cv::Mat &stats, int n,
    double gap, const ct_heights &heights, ct_groups_scratch &s,
    std::vector<ct_blob> &blobs);

/* Appends to parts the pieces of blob `label` (box: its bounding box in
 * labels, cells: its pixels): the blob is cut at the deepest column below
 * `valley` times the lower of the profile's peaks on either side, and each
 * piece again, until no valley is that deep. valley 0 keeps the blob
 * whole. */
void ct_split_blob (const cv::Mat &labels, int label, const cv::Rect &box,
    int cells, double valley, ct_groups_scratch &s,
    std::vector<ct_blob_part> &parts);

#endif
