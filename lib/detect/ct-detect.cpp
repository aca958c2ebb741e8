/* Motion detection behind the C API of ct-detect.h: OpenCV's MOG2, the
 * mask's morphology and its connected components. Every entry point catches
 * every exception; OpenCV types never leave this file. */
#include "ct-detect.h"

#include <algorithm>
#include <cmath>
#include <new>
#include <vector>

#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>
#include <opencv2/video/background_segm.hpp>

#include "ct-error-private.h"
#include "ct-groups.h"
#include "ct-tracker.h"

struct ct_detector {
  ct_detect_params params;
  cv::Ptr<cv::BackgroundSubtractorMOG2> mog;
  int width = 0, height = 0, channels = 0, scale = 0;
  cv::Mat rgb, small, mask, labels, stats, centroids, open_kernel,
      close_kernel;
  std::vector<ct_detection> objects;
  std::vector<ct_blob_part> parts;
  std::vector<ct_blob> blobs;
  ct_groups_scratch groups;
  ct_heights heights;
};

extern "C" void
ct_detect_params_init (ct_detect_params *p)
{
  p->history = 500;
  p->var_threshold = 16.0;
  p->learning_rate = -1.0;
  p->detect_shadows = 1;
  p->min_area = 100;
  p->max_area = 1 << 30;
  p->min_fill = 0.2;
  p->downscale = 1;
  p->split_valley = 0.6;
  p->stack_gap = 10.0;
}

extern "C" ct_status
ct_detect_params_validate (const ct_detect_params *p, ct_error *err)
{
  if (p == NULL)
    return ct_error_set (err, CT_ERR_INVALID, "detect: params is NULL");
  if (p->history < 1 || p->history > 100000)
    return ct_error_set (err, CT_ERR_INVALID,
        "detect: history %d not in 1..100000", p->history);
  if (!(p->var_threshold > 0.0 && p->var_threshold <= 10000.0))
    return ct_error_set (err, CT_ERR_INVALID,
        "detect: var_threshold %g not in (0, 10000]", p->var_threshold);
  if (!(p->learning_rate == -1.0
          || (p->learning_rate >= 0.0 && p->learning_rate <= 1.0)))
    return ct_error_set (err, CT_ERR_INVALID,
        "detect: learning_rate %g is neither -1 nor in [0, 1]",
        p->learning_rate);
  if (p->detect_shadows != 0 && p->detect_shadows != 1)
    return ct_error_set (err, CT_ERR_INVALID,
        "detect: detect_shadows %d is not 0 or 1", p->detect_shadows);
  if (p->min_area < 1 || p->min_area > (1 << 30) || p->max_area < p->min_area
      || p->max_area > (1 << 30))
    return ct_error_set (err, CT_ERR_INVALID,
        "detect: areas %d..%d not within 1..2^30 in order", p->min_area,
        p->max_area);
  if (!(p->min_fill >= 0.0 && p->min_fill <= 1.0))
    return ct_error_set (err, CT_ERR_INVALID,
        "detect: min_fill %g not in [0, 1]", p->min_fill);
  if (p->downscale < 1 || p->downscale > 8)
    return ct_error_set (err, CT_ERR_INVALID,
        "detect: downscale %d not in 1..8", p->downscale);
  if (!(p->split_valley >= 0.0 && p->split_valley <= 1.0))
    return ct_error_set (err, CT_ERR_INVALID,
        "detect: split_valley %g not in [0, 1]", p->split_valley);
  if (!(p->stack_gap >= 0.0 && p->stack_gap <= 10.0))
    return ct_error_set (err, CT_ERR_INVALID,
        "detect: stack_gap %g not in [0, 10]", p->stack_gap);
  return CT_OK;
}

/* The closing joins the parts of one walker that the background splits
 * (legs, torso): 9 px of the frame, odd and 3 at least in the model's. */
#define CLOSE_PX 9

static void
start_model (ct_detector *d)
{
  d->mog = cv::createBackgroundSubtractorMOG2 (d->params.history,
      d->params.var_threshold, d->params.detect_shadows != 0);
  ct_heights_reset (d->heights);
  int s = d->params.downscale;
  if (s != d->scale) {
    int k = (int) std::lround ((double) CLOSE_PX / s) | 1;
    d->close_kernel = cv::getStructuringElement (cv::MORPH_ELLIPSE,
        cv::Size (std::max (k, 3), std::max (k, 3)));
    d->scale = s;
  }
}

extern "C" ct_status
ct_detector_new (const ct_detect_params *p, ct_detector **out, ct_error *err)
{
  if (out == NULL)
    return ct_error_set (err, CT_ERR_INVALID, "detect: out is NULL");
  *out = NULL;
  ct_status st = ct_detect_params_validate (p, err);
  if (st != CT_OK)
    return st;
  try {
    ct_detector *d = new ct_detector ();
    d->params = *p;
    start_model (d);
    /* Opening removes speckle a pixel or two wide. */
    d->open_kernel = cv::getStructuringElement (cv::MORPH_ELLIPSE,
        cv::Size (3, 3));
    *out = d;
    return CT_OK;
  } catch (const std::bad_alloc &) {
    return ct_error_set (err, CT_ERR_NOMEM, "detect: out of memory");
  } catch (...) {
    return ct_error_set (err, CT_ERR_INTERNAL, "detect: creation failed");
  }
}

extern "C" void
ct_detector_free (ct_detector *d)
{
  try {
    delete d;
  } catch (...) {
    /* A destructor that throws leaves nothing for the caller to do. */
  }
}

extern "C" ct_status
ct_detector_set_params (ct_detector *d, const ct_detect_params *p,
    ct_error *err)
{
  if (d == NULL)
    return ct_error_set (err, CT_ERR_INVALID, "detect: NULL detector");
  ct_status st = ct_detect_params_validate (p, err);
  if (st != CT_OK)
    return st;
  bool restart = p->history != d->params.history
      || p->var_threshold != d->params.var_threshold
      || p->detect_shadows != d->params.detect_shadows
      || p->downscale != d->params.downscale;
  d->params = *p;
  if (restart)
    d->mog.release ();
  return CT_OK;
}

extern "C" void
ct_detector_reset (ct_detector *d)
{
  if (d == NULL)
    return;
  try {
    start_model (d);
  } catch (...) {
    d->mog.release ();
  }
  d->objects.clear ();
}

/* cells of the model's mask as an area in the frame's pixels, when it lies
 * within [min_area, max_area]; -1 otherwise. */
static double
frame_area (const ct_detector *d, int cells)
{
  double area = (double) cells * d->scale * d->scale;
  return area < d->params.min_area || area > d->params.max_area ? -1.0
      : area;
}

/* One object in the frame's pixels, clipped to it, when it is large
 * enough. */
static bool
add_object (ct_detector *d, const cv::Rect &r, int cells)
{
  double area = frame_area (d, cells);
  if (area < 0.0)
    return false;
  float s = (float) d->scale, fw = (float) d->width, fh = (float) d->height;
  ct_detection o;
  o.box.x = s * (float) r.x;
  o.box.y = s * (float) r.y;
  o.box.w = std::min (s * (float) r.width, fw - o.box.x);
  o.box.h = std::min (s * (float) r.height, fh - o.box.y);
  o.area = (int) std::min (area, (double) (1 << 30));
  d->objects.push_back (o);
  return true;
}

/* The mask's connected components, those stacked one above another
 * merged, that pass the size and fill filters, each split where it holds
 * objects side by side, largest first. */
static void
collect (ct_detector *d)
{
  const ct_detect_params &p = d->params;
  int n = cv::connectedComponentsWithStats (d->mask, d->labels, d->stats,
      d->centroids, 8, CV_32S);
  d->objects.clear ();
  ct_stack_blobs (d->labels, d->stats, n, p.stack_gap, d->heights,
      d->groups, d->blobs);
  for (const ct_blob &b : d->blobs) {
    if (frame_area (d, b.cells) < 0.0
        || b.cells < p.min_fill * (double) b.box.area ())
      continue;
    d->parts.clear ();
    ct_split_blob (d->labels, b.label, b.box, b.cells, p.split_valley,
        d->groups, d->parts);
    for (const ct_blob_part &part : d->parts)
      if (add_object (d, part.box, part.cells))
        ct_heights_add (d->heights, part.box);
  }
  ct_heights_fit (d->heights);
  std::stable_sort (d->objects.begin (), d->objects.end (),
      [] (const ct_detection &a, const ct_detection &b) {
        return a.area > b.area;
      });
}

extern "C" ct_status
ct_detector_process (ct_detector *d, const ct_frame *frame, ct_error *err)
{
  if (d == NULL)
    return ct_error_set (err, CT_ERR_INVALID, "detect: NULL detector");
  ct_status st = ct_frame_validate (frame, err);
  if (st != CT_OK)
    return st;
  try {
    int channels = frame->format == CT_FORMAT_GRAY8 ? 1 : 3;
    if (d->mog.empty () || frame->width != d->width
        || frame->height != d->height || channels != d->channels) {
      start_model (d);
      d->width = frame->width;
      d->height = frame->height;
      d->channels = channels;
    }
    /* Colour, where MOG2 tells a shadow (the background darker, its hue
     * kept) from an object; the luma alone of a grey camera. */
    cv::Mat img;
    if (channels == 1) {
      img = cv::Mat (frame->height, frame->width, CV_8UC1,
          const_cast<uint8_t *> (frame->planes[0]),
          (size_t) frame->strides[0]);
    } else {
      d->rgb.create (frame->height, frame->width, CV_8UC3);
      st = ct_frame_to_rgb (frame, d->rgb.data, (int) d->rgb.step, err);
      if (st != CT_OK)
        return st;
      img = d->rgb;
    }
    if (d->scale > 1) {
      cv::resize (img, d->small, cv::Size (), 1.0 / d->scale,
          1.0 / d->scale, cv::INTER_AREA);
      img = d->small;
    }
    d->mog->apply (img, d->mask, d->params.learning_rate);
    /* MOG2 marks shadows 127 and foreground 255. */
    cv::threshold (d->mask, d->mask, 200, 255, cv::THRESH_BINARY);
    cv::morphologyEx (d->mask, d->mask, cv::MORPH_OPEN, d->open_kernel);
    cv::morphologyEx (d->mask, d->mask, cv::MORPH_CLOSE, d->close_kernel);
    collect (d);
    return CT_OK;
  } catch (const cv::Exception &e) {
    d->objects.clear ();
    return ct_error_set (err, CT_ERR_INTERNAL, "detect: OpenCV: %s",
        e.what ());
  } catch (const std::bad_alloc &) {
    d->objects.clear ();
    return ct_error_set (err, CT_ERR_NOMEM, "detect: out of memory");
  } catch (...) {
    d->objects.clear ();
    return ct_error_set (err, CT_ERR_INTERNAL, "detect: unknown failure");
  }
}

extern "C" const ct_detection *
ct_detector_objects (const ct_detector *d, int *n)
{
  if (n != NULL)
    *n = d != NULL ? (int) d->objects.size () : 0;
  return d != NULL ? d->objects.data () : NULL;
}
