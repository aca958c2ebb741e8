/* The KLT shim of cornertrack: OpenCV's Shi-Tomasi detector and pyramidal
 * Lucas-Kanade behind the C API of ct-klt.h. Every entry point catches every
 * exception; OpenCV types never leave this file. */
#include "ct-klt.h"

#include <algorithm>
#include <cmath>
#include <new>
#include <utility>
#include <vector>

#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>
#include <opencv2/video/tracking.hpp>

#include "ct-error-private.h"

/* A region of ct_klt_process in whole pixels of the frame, and the level it
 * is searched on. */
struct search_roi {
  cv::Rect rect;
  int level;
};

/* Features handed to one Lucas-Kanade pass: where each was, where the pass
 * starts looking for it, and its place in ct_klt.out. */
struct lk_batch {
  std::vector<cv::Point2f> from, to, back;
  std::vector<uchar> status, back_status;
  std::vector<float> residual, back_residual;
  std::vector<size_t> slot;

  void clear ()
  {
    from.clear ();
    to.clear ();
    slot.clear ();
  }
  void add (const cv::Point2f &was, const cv::Point2f &guess, size_t s)
  {
    from.push_back (was);
    to.push_back (guess);
    slot.push_back (s);
  }
  void reserve (size_t n)
  {
    for (std::vector<cv::Point2f> *v : { &from, &to, &back })
      v->reserve (n);
    status.reserve (n);
    back_status.reserve (n);
    residual.reserve (n);
    back_residual.reserve (n);
    slot.reserve (n);
  }
};

struct ct_klt {
  ct_klt_params params;
  cv::Size win;
  int width = 0, height = 0;
  uint32_t next_id = 1;
  bool have_prev = false;

  /* Kept across frames and swapped, so that steady state allocates nothing:
   * OpenCV reuses a pyramid level whose size and type already match. */
  std::vector<cv::Mat> pyr_prev, pyr_cur;
  cv::Mat mask, level_mask;
  std::vector<search_roi> rois;
  std::vector<cv::Point2f> corners;
  lk_batch guessed, searched;
  std::vector<ct_klt_feature> feats, out;

  /* The global motion's: the coarse level as float, the window, and the
   * spectra of this frame and of the frame before, kept so that each
   * frame is transformed once. spec_frame is the frame spec_prev is of. */
  uint64_t frame = 0, spec_frame = 0;
  cv::Mat coarse, hann, spec_prev, spec_cur, cross, corr;
};

extern "C" void
ct_klt_params_init (ct_klt_params *p)
{
  p->max_features = 500;
  p->quality_level = 0.01;
  p->min_distance = 5.0;
  p->window_size = 15;
  p->pyramid_levels = 3;
  p->predicted_levels = 1;
  p->fb_threshold = 1.0;
  p->max_residual = 20.0;
  p->max_iterations = 30;
  p->epsilon = 0.01;
  p->min_eigen = 1e-4;
}

extern "C" ct_status
ct_klt_params_validate (const ct_klt_params *p, ct_error *err)
{
  if (p == NULL)
    return ct_error_set (err, CT_ERR_INVALID, "klt: params is NULL");
  if (p->max_features < CT_KLT_MAX_FEATURES_MIN
      || p->max_features > CT_KLT_MAX_FEATURES_MAX)
    return ct_error_set (err, CT_ERR_INVALID,
        "klt: max_features %d not in %d..%d", p->max_features,
        CT_KLT_MAX_FEATURES_MIN, CT_KLT_MAX_FEATURES_MAX);
  if (!(p->quality_level > 0.0 && p->quality_level < 1.0))
    return ct_error_set (err, CT_ERR_INVALID,
        "klt: quality_level %g not in (0, 1)", p->quality_level);
  if (!(p->min_distance >= 0.0 && p->min_distance < 1000.0))
    return ct_error_set (err, CT_ERR_INVALID,
        "klt: min_distance %g not in [0, 1000)", p->min_distance);
  if (p->window_size < 5 || p->window_size > 63 || p->window_size % 2 == 0)
    return ct_error_set (err, CT_ERR_INVALID,
        "klt: window_size %d is not odd in 5..63", p->window_size);
  if (p->pyramid_levels < 0 || p->pyramid_levels > 8)
    return ct_error_set (err, CT_ERR_INVALID,
        "klt: pyramid_levels %d not in 0..8", p->pyramid_levels);
  if (p->predicted_levels < 0 || p->predicted_levels > 8)
    return ct_error_set (err, CT_ERR_INVALID,
        "klt: predicted_levels %d not in 0..8", p->predicted_levels);
  if (!(p->fb_threshold > 0.0))
    return ct_error_set (err, CT_ERR_INVALID,
        "klt: fb_threshold %g is not positive", p->fb_threshold);
  if (!(p->max_residual > 0.0))
    return ct_error_set (err, CT_ERR_INVALID,
        "klt: max_residual %g is not positive", p->max_residual);
  if (p->max_iterations < 1 || p->max_iterations > 100)
    return ct_error_set (err, CT_ERR_INVALID,
        "klt: max_iterations %d not in 1..100", p->max_iterations);
  if (!(p->epsilon > 0.0))
    return ct_error_set (err, CT_ERR_INVALID,
        "klt: epsilon %g is not positive", p->epsilon);
  if (!(p->min_eigen > 0.0))
    return ct_error_set (err, CT_ERR_INVALID,
        "klt: min_eigen %g is not positive", p->min_eigen);
  return CT_OK;
}

extern "C" ct_status
ct_klt_new (const ct_klt_params *p, ct_klt **out, ct_error *err)
{
  if (out == NULL)
    return ct_error_set (err, CT_ERR_INVALID, "klt: out is NULL");
  *out = NULL;
  ct_status st = ct_klt_params_validate (p, err);
  if (st != CT_OK)
    return st;
  try {
    ct_klt *klt = new ct_klt ();
    klt->params = *p;
    klt->win = cv::Size (p->window_size, p->window_size);
    size_t cap = (size_t) p->max_features;
    klt->guessed.reserve (cap);
    klt->searched.reserve (cap);
    klt->corners.reserve (cap);
    klt->rois.reserve (64);
    /* Live features plus those reported lost this frame. */
    klt->feats.reserve (2 * cap);
    klt->out.reserve (2 * cap);
    *out = klt;
    return CT_OK;
  } catch (const std::bad_alloc &) {
    return ct_error_set (err, CT_ERR_NOMEM, "klt: out of memory");
  } catch (...) {
    return ct_error_set (err, CT_ERR_INTERNAL, "klt: context creation failed");
  }
}

extern "C" void
ct_klt_free (ct_klt *klt)
{
  try {
    delete klt;
  } catch (...) {
    /* A destructor that throws leaves nothing for the caller to do. */
  }
}

static void
forget (ct_klt *klt)
{
  klt->have_prev = false;
  klt->spec_frame = 0;
  klt->feats.clear ();
  klt->out.clear ();
}

extern "C" void
ct_klt_reset (ct_klt *klt)
{
  if (klt != NULL)
    forget (klt);
}

static bool
inside (const ct_klt *klt, const cv::Point2f &p)
{
  return p.x >= 0.0f && p.y >= 0.0f && p.x <= (float) (klt->width - 1)
      && p.y <= (float) (klt->height - 1);
}

/* The forward pass over `levels` pyramid levels, then the backward check.
 * The backward pass starts at the point it must return to, so it needs no
 * pyramid: the coarse levels are there to catch a large motion, and here
 * they only let a right track on a blurred frame wander off and be
 * rejected. */
static void
follow (ct_klt *klt, lk_batch &b, int levels, int flags)
{
  if (b.from.empty ())
    return;
  const ct_klt_params &p = klt->params;
  cv::TermCriteria crit (cv::TermCriteria::COUNT | cv::TermCriteria::EPS,
      p.max_iterations, p.epsilon);
  cv::calcOpticalFlowPyrLK (klt->pyr_prev, klt->pyr_cur, b.from, b.to,
      b.status, b.residual, klt->win, levels, crit, flags, p.min_eigen);
  b.back = b.from;
  cv::calcOpticalFlowPyrLK (klt->pyr_cur, klt->pyr_prev, b.to, b.back,
      b.back_status, b.back_residual, klt->win, 0, crit,
      cv::OPTFLOW_USE_INITIAL_FLOW, p.min_eigen);
}

/* Writes the outcome of the k-th feature of b into its slot of klt->out if
 * it was followed, or if no later pass will seek it; says which. */
static bool
settle (ct_klt *klt, const lk_batch &b, size_t k, bool last)
{
  const ct_klt_params &p = klt->params;
  const cv::Point2f &q = b.to[k];
  ct_feature_status status = CT_FEATURE_TRACKED;
  ct_lost_reason reason = CT_LOST_NONE;
  if (!inside (klt, q) || !std::isfinite (q.x) || !std::isfinite (q.y)) {
    status = CT_FEATURE_OUT_OF_BOUNDS;
  } else if (!b.status[k]) {
    status = CT_FEATURE_LOST;
    reason = CT_LOST_NOT_FOUND;
  } else if (b.residual[k] > p.max_residual) {
    status = CT_FEATURE_LOST;
    reason = CT_LOST_RESIDUAL;
  } else if (!b.back_status[k]
      || cv::norm (b.back[k] - b.from[k]) > p.fb_threshold) {
    status = CT_FEATURE_LOST;
    reason = CT_LOST_FB_ERROR;
  }
  if (status != CT_FEATURE_TRACKED && !last)
    return false;
  ct_klt_feature &g = klt->out[b.slot[k]];
  g.status = status;
  g.reason = reason;
  g.dx = g.dy = 0.0f;
  if (status == CT_FEATURE_TRACKED) {
    g.dx = q.x - g.x;
    g.dy = q.y - g.y;
    g.x = q.x;
    g.y = q.y;
  }
  return true;
}

/* Follows every live feature of the previous frame into the current one and
 * writes the outcome into klt->out, in id order.
 *
 * Each feature is first sought around where its last motion puts it, on the
 * finest levels only (predicted_levels above the base): with the guess, the
 * coarse levels would only catch a change of motion, and a feature costs as
 * much on a coarse level as on the base. One lost that way (a new feature
 * that moves fast, a shake that reverses) is sought again from where it was
 * over the whole pyramid, as every feature once was. The front end of
 * VINS-Fusion (Qin et al., 2019) tracks the same way, frame by frame; here
 * each feature falls back on its own. */
static void
track (ct_klt *klt)
{
  const ct_klt_params &p = klt->params;
  lk_batch &guessed = klt->guessed, &searched = klt->searched;
  guessed.clear ();
  searched.clear ();
  for (const ct_klt_feature &f : klt->feats)
    if (f.status == CT_FEATURE_TRACKED || f.status == CT_FEATURE_NEW) {
      guessed.add (cv::Point2f (f.x, f.y), cv::Point2f (f.x + f.dx,
              f.y + f.dy), klt->out.size ());
      klt->out.push_back (f);
    }
  follow (klt, guessed, std::min (p.predicted_levels, p.pyramid_levels),
      cv::OPTFLOW_USE_INITIAL_FLOW);
  for (size_t k = 0; k < guessed.from.size (); k++)
    if (!settle (klt, guessed, k, false))
      searched.add (guessed.from[k], guessed.from[k], guessed.slot[k]);
  follow (klt, searched, p.pyramid_levels, 0);
  for (size_t k = 0; k < searched.from.size (); k++)
    settle (klt, searched, k, true);
}

/* Marks where new corners may appear: the regions (or the whole frame), less
 * a disc of min_distance around every live feature. */
static void
build_mask (ct_klt *klt, const ct_klt_region *regions, int n_regions)
{
  std::vector<search_roi> &rois = klt->rois;
  cv::Rect frame (0, 0, klt->width, klt->height);
  /* With derivatives, the pyramid holds an image and its gradients a level. */
  int top = (int) klt->pyr_cur.size () / 2 - 1;
  rois.clear ();
  if (regions == NULL) {
    rois.push_back ({ frame, 0 });
  } else {
    for (int i = 0; i < n_regions; i++) {
      const ct_box &b = regions[i].box;
      if (!(std::isfinite (b.x) && std::isfinite (b.y) && std::isfinite (b.w)
              && std::isfinite (b.h)))
        continue;
      int x0 = (int) std::floor (b.x), y0 = (int) std::floor (b.y);
      int x1 = (int) std::ceil (b.x + b.w), y1 = (int) std::ceil (b.y + b.h);
      cv::Rect r = cv::Rect (x0, y0, x1 - x0, y1 - y0) & frame;
      int level = std::max (0, std::min (regions[i].level, top));
      if (r.area () > 0)
        rois.push_back ({ r, level });
    }
  }
  klt->mask.create (klt->height, klt->width, CV_8UC1);
  klt->mask.setTo (0);
  for (const search_roi &r : rois)
    klt->mask (r.rect).setTo (255);
  int radius = (int) std::ceil (klt->params.min_distance);
  if (radius > 0)
    for (const ct_klt_feature &f : klt->out)
      if (f.status == CT_FEATURE_TRACKED)
        cv::circle (klt->mask, cv::Point ((int) std::lround (f.x),
                (int) std::lround (f.y)), radius, cv::Scalar (0), -1);
}

/* The part of pyramid level `level` that covers rect, and the frame's mask
 * read at the first frame pixel each of its pixels covers. */
static cv::Rect
mask_on_level (ct_klt *klt, const cv::Rect &rect, int level, cv::Mat &mask)
{
  const cv::Mat &img = klt->pyr_cur[2 * level];
  int s = 1 << level;
  cv::Rect r = cv::Rect (rect.x / s, rect.y / s,
      (rect.x + rect.width + s - 1) / s - rect.x / s,
      (rect.y + rect.height + s - 1) / s - rect.y / s)
      & cv::Rect (0, 0, img.cols, img.rows);
  mask.create (r.height, r.width, CV_8UC1);
  for (int y = 0; y < r.height; y++) {
    int fy = std::min ((r.y + y) * s, klt->height - 1);
    const uchar *src = klt->mask.ptr<uchar> (fy);
    uchar *dst = mask.ptr<uchar> (y);
    for (int x = 0; x < r.width; x++)
      dst[x] = src[std::min ((r.x + x) * s, klt->width - 1)];
  }
  return r;
}

static void
detect (ct_klt *klt, const cv::Mat &img, const ct_klt_region *regions,
    int n_regions)
{
  const ct_klt_params &p = klt->params;
  int alive = 0;
  for (const ct_klt_feature &f : klt->out)
    alive += f.status == CT_FEATURE_TRACKED;
  int budget = p.max_features - alive;
  if (budget <= 0)
    return;

  const std::vector<search_roi> &rois = klt->rois;
  build_mask (klt, regions, n_regions);
  int radius = (int) std::ceil (p.min_distance);
  for (size_t r = 0; r < rois.size () && budget > 0; r++) {
    /* Share what is left among the regions still to search. */
    int want = (int) ((budget + (rois.size () - r) - 1) / (rois.size () - r));
    int level = rois[r].level, s = 1 << level;
    cv::Rect roi = rois[r].rect;
    cv::Mat mask;   /* a header: level 0 reads the frame's mask in place */
    if (level == 0) {
      mask = klt->mask (roi);
    } else {
      roi = mask_on_level (klt, roi, level, klt->level_mask);
      mask = klt->level_mask;
    }
    if (roi.width < 3 || roi.height < 3)
      continue;
    const cv::Mat &src = level == 0 ? img : klt->pyr_cur[2 * level];
    cv::goodFeaturesToTrack (src (roi), klt->corners, want, p.quality_level,
        p.min_distance / s, mask, 3, false, 0.04);
    for (const cv::Point2f &c : klt->corners) {
      ct_klt_feature f;
      /* Pixel x of level l covers pixels s x .. s x + s - 1 of the frame. */
      f.x = (c.x + (float) roi.x) * (float) s + (float) (s - 1) / 2.0f;
      f.y = (c.y + (float) roi.y) * (float) s + (float) (s - 1) / 2.0f;
      if (f.x > (float) (klt->width - 1) || f.y > (float) (klt->height - 1))
        continue;
      f.id = klt->next_id++;
      f.dx = f.dy = 0.0f;
      f.status = CT_FEATURE_NEW;
      f.reason = CT_LOST_NONE;
      klt->out.push_back (f);
      budget--;
      /* Keeps overlapping regions from detecting the same corner twice. */
      if (radius > 0 && r + 1 < rois.size ())
        cv::circle (klt->mask, cv::Point ((int) std::lround (f.x),
                (int) std::lround (f.y)), radius, cv::Scalar (0), -1);
    }
  }
}

extern "C" ct_status
ct_klt_process (ct_klt *klt, const ct_gray_view *frame,
    const ct_klt_region *regions, int n_regions, ct_error *err)
{
  if (klt == NULL || frame == NULL)
    return ct_error_set (err, CT_ERR_INVALID, "klt: NULL context or frame");
  if (frame->data == NULL)
    return ct_error_set (err, CT_ERR_INVALID, "klt: frame has no pixels");
  if (frame->width < 8 || frame->height < 8)
    return ct_error_set (err, CT_ERR_INVALID,
        "klt: frame %dx%d is smaller than 8x8", frame->width, frame->height);
  if (frame->stride < frame->width)
    return ct_error_set (err, CT_ERR_INVALID,
        "klt: stride %d is less than width %d", frame->stride, frame->width);
  if (n_regions < 0 || (regions == NULL && n_regions != 0))
    return ct_error_set (err, CT_ERR_INVALID,
        "klt: %d regions with a %s array", n_regions,
        regions ? "non-NULL" : "NULL");
  try {
    if (frame->width != klt->width || frame->height != klt->height) {
      forget (klt);
      klt->width = frame->width;
      klt->height = frame->height;
    }
    /* A view over the caller's pixels, not a copy; the pyramid's base level
     * is OpenCV's own bordered copy, which must outlive the caller's frame
     * because it is tracked from at the next call. */
    cv::Mat img (frame->height, frame->width, CV_8UC1,
        const_cast<uint8_t *> (frame->data), (size_t) frame->stride);
    cv::buildOpticalFlowPyramid (img, klt->pyr_cur, klt->win,
        klt->params.pyramid_levels, true);

    klt->out.clear ();
    if (klt->have_prev)
      track (klt);
    detect (klt, img, regions, n_regions);

    std::swap (klt->feats, klt->out);
    std::swap (klt->pyr_prev, klt->pyr_cur);
    klt->have_prev = true;
    klt->frame++;
    return CT_OK;
  } catch (const cv::Exception &e) {
    forget (klt);
    return ct_error_set (err, CT_ERR_INTERNAL, "klt: OpenCV: %s", e.what ());
  } catch (const std::bad_alloc &) {
    forget (klt);
    return ct_error_set (err, CT_ERR_NOMEM, "klt: out of memory");
  } catch (const std::exception &e) {
    forget (klt);
    return ct_error_set (err, CT_ERR_INTERNAL, "klt: %s", e.what ());
  } catch (...) {
    forget (klt);
    return ct_error_set (err, CT_ERR_INTERNAL, "klt: unknown failure");
  }
}

/* The coarse level the global motion is measured on: a quarter of the size
 * at most, where a DFT of a 768x576 frame costs a fraction of a
 * millisecond. */
static int
coarse_level (const ct_klt *klt)
{
  /* The transform's cost follows the level's area, and a pixel of any
   * level is enough, as the features refine it: frames wider than 1280 px
   * go one level up while the pyramid has one. */
  int top = klt->params.pyramid_levels, level = top < 2 ? top : 2;
  while (level < top && (klt->width >> level) > 320)
    level++;
  return level;
}

extern "C" int
ct_klt_global_level (const ct_klt *klt)
{
  return klt != NULL ? coarse_level (klt) : 0;
}

/* The windowed spectrum of one coarse level, into out. */
static void
spectrum (ct_klt *klt, const cv::Mat &level, cv::Mat &out)
{
  level.convertTo (klt->coarse, CV_32F);
  if (klt->hann.size () != level.size ())
    cv::createHanningWindow (klt->hann, level.size (), CV_32F);
  cv::multiply (klt->coarse, klt->hann, klt->coarse);
  cv::dft (klt->coarse, out, cv::DFT_COMPLEX_OUTPUT);
}

/* The peak of the correlation surface, with its sub-pixel centroid over the
 * 5x5 around it as cv::phaseCorrelate takes it (the surface wraps), as a
 * shift in [-size/2, size/2). */
static cv::Point2d
peak (const cv::Mat &c, double *response)
{
  cv::Point at;
  cv::minMaxLoc (c, NULL, NULL, NULL, &at);
  double sw = 0.0, sx = 0.0, sy = 0.0;
  for (int dy = -2; dy <= 2; dy++) {
    const float *row = c.ptr<float> ((at.y + dy + c.rows) % c.rows);
    for (int dx = -2; dx <= 2; dx++) {
      double v = row[(at.x + dx + c.cols) % c.cols];
      sw += v;
      sx += v * dx;
      sy += v * dy;
    }
  }
  *response = sw;
  cv::Point2d s (at.x, at.y);
  if (sw > 0.0) {
    s.x += sx / sw;
    s.y += sy / sw;
  }
  if (s.x >= c.cols / 2.0)
    s.x -= c.cols;
  if (s.y >= c.rows / 2.0)
    s.y -= c.rows;
  return s;
}

extern "C" ct_status
ct_klt_global_motion (ct_klt *klt, double *dx, double *dy, double *response,
    ct_error *err)
{
  if (klt == NULL || dx == NULL || dy == NULL)
    return ct_error_set (err, CT_ERR_INVALID, "klt: NULL argument");
  *dx = *dy = 0.0;
  if (response != NULL)
    *response = 0.0;
  /* After ct_klt_process the current frame's pyramid is pyr_prev. */
  int level = coarse_level (klt);
  size_t at = 2 * (size_t) level; /* levels interleave with derivatives */
  if (!klt->have_prev || klt->pyr_prev.size () <= at
      || klt->pyr_cur.size () <= at)
    return CT_OK;
  try {
    const cv::Mat &cur = klt->pyr_prev[at], &prev = klt->pyr_cur[at];
    if (cur.size () != prev.size () || cur.cols < 8 || cur.rows < 8)
      return CT_OK;
    /* The frame before's spectrum is kept unless that frame was skipped
     * (or this one is asked for twice). */
    if (klt->spec_frame + 1 != klt->frame || klt->spec_prev.size () !=
        cv::Size (cur.cols, cur.rows))
      spectrum (klt, prev, klt->spec_prev);
    spectrum (klt, cur, klt->spec_cur);
    /* The normalised cross-power spectrum (Kuglin and Hines, 1975): its
     * inverse peaks at the shift of cur from prev. */
    cv::mulSpectrums (klt->spec_cur, klt->spec_prev, klt->cross, 0, true);
    for (int y = 0; y < klt->cross.rows; y++) {
      cv::Vec2f *row = klt->cross.ptr<cv::Vec2f> (y);
      for (int x = 0; x < klt->cross.cols; x++) {
        float m = std::hypot (row[x][0], row[x][1]);
        row[x] = m > 1e-12f ? row[x] / m : cv::Vec2f (0.0f, 0.0f);
      }
    }
    cv::idft (klt->cross, klt->corr, cv::DFT_REAL_OUTPUT | cv::DFT_SCALE);
    std::swap (klt->spec_prev, klt->spec_cur);
    klt->spec_frame = klt->frame;
    double r = 0.0;
    cv::Point2d s = peak (klt->corr, &r);
    double scale = (double) (1 << level);
    if (std::isfinite (s.x) && std::isfinite (s.y)) {
      *dx = s.x * scale;
      *dy = s.y * scale;
      if (response != NULL)
        *response = std::min (std::max (r, 0.0), 1.0);
    }
    return CT_OK;
  } catch (const cv::Exception &e) {
    return ct_error_set (err, CT_ERR_INTERNAL, "klt: OpenCV: %s", e.what ());
  } catch (const std::bad_alloc &) {
    return ct_error_set (err, CT_ERR_NOMEM, "klt: out of memory");
  } catch (...) {
    return ct_error_set (err, CT_ERR_INTERNAL, "klt: global motion failed");
  }
}

extern "C" const ct_klt_feature *
ct_klt_features (const ct_klt *klt, int *n_features)
{
  if (klt == NULL) {
    if (n_features != NULL)
      *n_features = 0;
    return NULL;
  }
  if (n_features != NULL)
    *n_features = (int) klt->feats.size ();
  return klt->feats.data ();
}
