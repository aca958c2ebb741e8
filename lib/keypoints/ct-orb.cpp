/* OpenCV's ORB behind the C API of ct-orb.h. Every entry point catches every
 * exception. */
#include "ct-orb.h"

#include <cmath>
#include <cstring>
#include <new>
#include <vector>

#include <opencv2/core.hpp>
#include <opencv2/features2d.hpp>
#include <opencv2/imgproc.hpp>

#include "ct-error-private.h"

/* ORB's edge threshold and patch size, px (OpenCV's default for both). */
#define EDGE 31

/* Frames wider than this are searched at half their size: ORB costs
 * about 25 ms a 1920x1080 frame, and at that size the people it recovers
 * are hundreds of pixels tall. The same width sends the camera's motion one
 * pyramid level up (ct-klt.cpp). */
#define HALVE_ABOVE 1280

struct ct_orb {
  cv::Ptr<cv::ORB> orb;
  std::vector<cv::KeyPoint> cv_kps;
  cv::Mat desc, half;
  std::vector<ct_keypoint> kps;
};

extern "C" ct_status
ct_orb_new (int max_keypoints, ct_orb **out, ct_error *err)
{
  if (out == NULL)
    return ct_error_set (err, CT_ERR_INVALID, "orb: out is NULL");
  *out = NULL;
  if (max_keypoints < 1 || max_keypoints > 100000)
    return ct_error_set (err, CT_ERR_INVALID,
        "orb: max_keypoints %d not in 1..100000", max_keypoints);
  try {
    ct_orb *o = new ct_orb ();
    /* OpenCV's defaults, the patch's reach given as EDGE because the
     * windows are grown by it: 8 levels of 1.2, FAST corners ranked by
     * their Harris score. */
    o->orb = cv::ORB::create (max_keypoints, 1.2f, 8, EDGE, 0, 2,
        cv::ORB::HARRIS_SCORE, EDGE);
    o->cv_kps.reserve ((size_t) max_keypoints);
    o->kps.reserve ((size_t) max_keypoints);
    *out = o;
    return CT_OK;
  } catch (const std::bad_alloc &) {
    return ct_error_set (err, CT_ERR_NOMEM, "orb: out of memory");
  } catch (...) {
    return ct_error_set (err, CT_ERR_INTERNAL, "orb: creation failed");
  }
}

extern "C" void
ct_orb_free (ct_orb *orb)
{
  try {
    delete orb;
  } catch (...) {
    /* Nothing is left for the caller to do. */
  }
}

extern "C" ct_status
ct_orb_detect (ct_orb *orb, const ct_gray_view *frame, ct_box roi,
    const ct_keypoint **kps, int *n, ct_error *err)
{
  if (orb == NULL || frame == NULL || frame->data == NULL || kps == NULL
      || n == NULL)
    return ct_error_set (err, CT_ERR_INVALID, "orb: NULL argument");
  if (frame->width < 1 || frame->height < 1 || frame->stride < frame->width)
    return ct_error_set (err, CT_ERR_INVALID, "orb: bad %dx%d frame, "
        "stride %d", frame->width, frame->height, frame->stride);
  *kps = NULL;
  *n = 0;
  try {
    cv::Mat img (frame->height, frame->width, CV_8UC1,
        const_cast<uint8_t *> (frame->data), (size_t) frame->stride);
    /* ORB finds no keypoint within its patch's reach of the image's edge:
     * the region is grown by that much, so that its own edge is searched. */
    int f = frame->width > HALVE_ABOVE ? 2 : 1, edge = f * EDGE;
    orb->kps.clear ();
    if (!(std::isfinite (roi.x) && std::isfinite (roi.y)
            && std::isfinite (roi.w) && std::isfinite (roi.h)))
      return CT_OK;
    /* Clamped to the frame before the casts: a window that has widened for
     * long reaches far beyond it. */
    auto at = [] (float v, int hi) {
      return (int) std::min (std::max (v, 0.0f), (float) hi);
    };
    int x0 = at (std::floor (roi.x) - edge, frame->width);
    int y0 = at (std::floor (roi.y) - edge, frame->height);
    int x1 = at (std::ceil (roi.x + roi.w) + edge, frame->width);
    int y1 = at (std::ceil (roi.y + roi.h) + edge, frame->height);
    cv::Rect r (x0, y0, x1 - x0, y1 - y0);
    if (r.width <= 2 * edge || r.height <= 2 * edge)
      return CT_OK;
    cv::Mat in = img (r);
    if (f == 2) {
      cv::resize (in, orb->half, cv::Size (), 0.5, 0.5, cv::INTER_AREA);
      in = orb->half;
    }
    orb->orb->detectAndCompute (in, cv::noArray (), orb->cv_kps, orb->desc);
    /* A pixel of the half covers two of the frame: its centre is at 2x +
     * 0.5. */
    float scale = (float) f, offset = (scale - 1.0f) / 2.0f;
    for (size_t i = 0; i < orb->cv_kps.size (); i++) {
      ct_keypoint k;
      k.x = orb->cv_kps[i].pt.x * scale + offset + (float) r.x;
      k.y = orb->cv_kps[i].pt.y * scale + offset + (float) r.y;
      std::memcpy (k.d, orb->desc.ptr<uint8_t> ((int) i), CT_ORB_BYTES);
      orb->kps.push_back (k);
    }
    *kps = orb->kps.data ();
    *n = (int) orb->kps.size ();
    return CT_OK;
  } catch (const cv::Exception &e) {
    return ct_error_set (err, CT_ERR_INTERNAL, "orb: OpenCV: %s", e.what ());
  } catch (const std::bad_alloc &) {
    return ct_error_set (err, CT_ERR_NOMEM, "orb: out of memory");
  } catch (...) {
    return ct_error_set (err, CT_ERR_INTERNAL, "orb: detection failed");
  }
}
