/* cornertrack internals, shared by the core's modules and by the tests that
 * check their mathematics. Not installed. */
#ifndef CT_PRIVATE_H
#define CT_PRIVATE_H

#include <stdbool.h>
#include <stddef.h>
#include <stdint.h>

#include "ct-tracker.h"
#include "klt/ct-klt.h"

#define CT_HIST_BINS 512 /* RGB 8x8x8, sec. 5 */

typedef struct {
  float x, y;
} ct_pt;

/* ---- frame: colour bin map (ct-frame.c) ---- */

/* Each pixel's colour bin b(x) of eq. 3, filled on demand inside the regions
 * the targets need, so that every format gives the same histograms. Filling
 * goes by blocks of CT_BINMAP_BLOCK x CT_BINMAP_BLOCK pixels, each stamped
 * with the frame it was filled for, so that the regions of several targets
 * and steps cost each pixel one conversion a frame. */
typedef struct {
  int width, height;
  uint16_t *bins;   /* width * height */
  uint32_t *stamp;  /* one per block, row-major; NULL: the map is complete */
  uint32_t frame;   /* the current frame's stamp, never 0 */
} ct_binmap;

#define CT_BINMAP_BLOCK 16

/* The bin of an RGB triple: R, G, B each quantised to 3 bits. */
static inline uint16_t
ct_rgb_bin (int r, int g, int b)
{
  return (uint16_t) (((r >> 5) << 6) | ((g >> 5) << 3) | (b >> 5));
}

/* BT.601 limited-range YCbCr to RGB, clamped to 0..255. */
void ct_yuv_to_rgb (int y, int u, int v, int rgb[3]);

/* Makes map->bins valid inside [x0, x1) x [y0, y1) (clipped) for frame:
 * fills the blocks there not yet filled since ct_binmap_new_frame(). */
void ct_binmap_fill (ct_binmap *map, const ct_frame *frame, int x0, int y0,
    int x1, int y1);

/* Allocates bins and stamps for width x height; false on failure (the map
 * is then left as it was). */
bool ct_binmap_resize (ct_binmap *map, int width, int height);
void ct_binmap_release (ct_binmap *map);

/* Marks every block stale: the next fills convert the new frame. */
void ct_binmap_new_frame (ct_binmap *map);

/* ---- colour likelihood (ct-colour.c), eq. 3 and 9 ---- */

/* Scratch for one patch histogram: a dense 512-bin array kept zero between
 * uses, and the list of bins touched, so that a patch costs its pixels and
 * not 512 bins. */
typedef struct {
  float dense[CT_HIST_BINS];
  uint16_t touched[CT_HIST_BINS];
  int n_touched;
} ct_hist_scratch;

/* The Epanechnikov profile k(r^2) = 1 - r^2 for r^2 < 1, else 0. */
static inline float
ct_epanechnikov (float r2)
{
  return r2 < 1.0f ? 1.0f - r2 : 0.0f;
}

/* Eq. 3: the kernel-weighted, normalised histogram of the patch of radius h
 * centred at (cx, cy), written densely into out[512]. Pixels outside the
 * frame are left out; an empty patch gives all zeros. */
void ct_patch_histogram (const ct_binmap *map, float cx, float cy, float h,
    float *out);

/* Bhattacharyya coefficient between the patch at (cx, cy) and the dense
 * reference ref[512], using scratch (left zeroed). */
double ct_patch_bhattacharyya (const ct_binmap *map, float cx, float cy,
    float h, const float *ref, ct_hist_scratch *scratch);

/* Divides the 512 bins of hist by total, when total is positive. */
void ct_hist_normalise (float *hist, float total);

/* Bhattacharyya coefficient sum_u sqrt(p_u q_u) of two dense histograms. */
double ct_bhattacharyya (const float *p, const float *q);

/* Eq. 9: the mean Bhattacharyya coefficient over the visible corners of one
 * particle; refs holds n reference histograms. Returns the count of visible
 * corners in *n_visible; 0 visible gives 0. */
double ct_colour_likelihood (const ct_binmap *map, const ct_pt *corners,
    const bool *visible, int n, float h, const float *refs,
    ct_hist_scratch *scratch, int *n_visible);

/* ---- box-level colour search (ct-meanshift.c) ---- */

/* The box's Epanechnikov-weighted histogram with the colours of the ring
 * margin px around it weighted down (corrected background weighting);
 * scratch holds 512 floats. */
void ct_box_model (const ct_binmap *map, ct_box b, float margin, float *model,
    float *scratch);

/* Bhattacharyya coefficient between the box's histogram and model. */
double ct_box_similarity (const ct_binmap *map, ct_box b, const float *model,
    float *scratch);

/* Mean shift of start's centre towards model, at most max_iterations steps
 * and max_shift px on each axis; the box keeps its size. *rho_start and
 * *rho: the coefficients at start (from the first step's histogram) and at
 * the result. The bins must cover start grown by max_shift. */
ct_box ct_mean_shift (const ct_binmap *map, ct_box start, const float *model,
    int max_iterations, float max_shift, float *scratch, double *rho_start,
    double *rho);

/* Mean-shift steps at most per frame; it stops earlier once a step moves the
 * box less than half a pixel. */
#define CT_MEAN_SHIFT_STEPS 20

/* The gain in Bhattacharyya coefficient a colour search must make for the
 * box to move (ct-target.c). */
#define CT_COLOUR_SEARCH_MARGIN 0.01

/* ---- shape likelihood (ct-shape.c), eq. 6-8 ---- */

/* Eq. 6: s = sum_j exp(-|z_j - x|^2 / scale^2) over the observed corners. */
double ct_shape_s (ct_pt x, const ct_pt *z, int n_z, double scale);

/* Eq. 7 and 8: exp(-V) with V = sum over visible i of (s_i - 1)^2. */
double ct_shape_likelihood (const ct_pt *corners, const bool *visible, int n,
    const ct_pt *z, int n_z, double scale);

/* Eq. 10. */
static inline double
ct_mixed_likelihood (double alpha, double p_shape, double p_colour)
{
  return alpha * p_shape + (1.0 - alpha) * p_colour;
}

/* ---- initialisation (ct-init.c), sec. 4.3 ---- */

/* Divides box into n zones holding equal numbers (within one) of the given
 * points, splitting the longer side at quantiles, and picks one point in each
 * zone at random. out[i] is the chosen point and out_index[i] its index in
 * points, or -1 for a zone with no point, whose centre out[i] then is.
 * index is scratch of n_points entries. */
void ct_init_zones (const ct_pt *points, int *index, int n_points, ct_box box,
    int n, ct_rng *rng, ct_pt *out, int *out_index);

/* ---- estimate and resampling (ct-estimate.c), eq. 1-2, sec. 4.3 ---- */

/* Normalises log weights in place into weights w (sum 1) with log-sum-exp.
 * All -inf gives uniform weights and returns false. */
bool ct_normalise_weights (const double *logw, double *w, int n);

/* The MMSE (weighted mean) or MAP (highest weight) estimate of n_particles
 * states of n corners each. */
void ct_estimate_state (const ct_pt *particles, const double *w,
    int n_particles, int n, ct_estimate kind, ct_pt *out);

/* Weighted RMS distance of the particles' corners from est, px. */
double ct_estimate_spread (const ct_pt *particles, const double *w,
    int n_particles, int n, const ct_pt *est);

/* Systematic resampling: out_index[m] is the particle copied into slot m. */
void ct_systematic_resample (const double *w, int n_particles, ct_rng *rng,
    int *out_index);

/* ---- proposal (ct-proposal.c), eq. 5 and the prior of eq. 1 ---- */

/* The branch of eq. 5 a corner uses this frame, and its Gaussian. */
typedef enum {
  CT_CASE_KLT,     /* N(x_{k-1} + KLT_i, sigma^2) */
  CT_CASE_AR2,     /* N(x_{k-1} + v_{k-1} T, 2 sigma^2) */
  CT_CASE_FEATURE  /* N(z_k(s), sigma^2): re-associated */
} ct_case;

typedef struct {
  ct_case kase;
  float mx, my; /* added to x_{k-1} (KLT, AR2) or absolute (FEATURE) */
  float var;    /* per coordinate */
} ct_corner_proposal;

/* Draws one corner from its proposal and returns log q of the draw. */
double ct_proposal_draw (const ct_corner_proposal *pr, ct_pt prev,
    ct_rng *rng, ct_pt *out);

/* log of the 2-D isotropic Gaussian density N(d; 0, var I) at offset d. */
double ct_log_gauss2 (double dx, double dy, double var);

/* The uniform windowed prior of eq. 1: true when every corner that does not
 * jump to a feature moved at most window px. */
bool ct_prior_inside (const ct_pt *prev, const ct_pt *cur,
    const ct_corner_proposal *pr, int n, double window);

/* ---- per-corner association state and targets (ct-target.c) ---- */

typedef struct {
  uint32_t feature;  /* associated KLT feature id, 0 for none */
  int lost_frames;   /* k - k_lost: frames without an associated feature */
  float vx, vy;      /* last KLT displacement, v_{k-1}(i) T of eq. 5 */
  bool has_motion;   /* vx, vy were measured (the corner was followed) */
  ct_corner_mode mode;
} ct_corner_state;

typedef enum {
  CT_TARGET_FREE,
  CT_TARGET_PENDING, /* waiting for a frame to place its corners */
  CT_TARGET_ACTIVE
} ct_target_phase;

typedef struct {
  ct_target_phase phase;
  uint32_t id;
  ct_box box;        /* current box; for a pending target, the initial one */
  ct_pt *particles;  /* n_particles * n_corners */
  ct_pt *spare;      /* the same size, for proposals and resampling */
  double *logw, *w;
  double *logq;      /* log q of each particle's last draw */
  int *index;        /* max (n_particles, n_corners) */
  ct_pt *est;        /* n_corners: x*_k */
  ct_corner *pub;    /* n_corners: what ct_track.corners points at */
  ct_corner_state *cs;
  ct_corner_proposal *prop;
  float *ref;        /* n_corners * 512: H*_{k-1}, colour reference */
  float *model;      /* 512: the whole box's colour, for the box search */
  double box_rho;    /* the box search's coefficient, -1 when it did not run */
  bool *visible;     /* n_corners scratch */
  ct_pt *prev;       /* n_corners: x*_{k-1}, for the box update */
  float box_vx, box_vy; /* the box's last measured motion, px per frame */
  float confidence;
  ct_track_state state;
  int age, since_confident, lost_streak;
  bool duplicate;       /* on the same object as a better-matching target */
  int duplicate_streak;
  int resamples;     /* resampling steps so far, for tests */
} ct_target;

/* The frame as every target sees it in one step. */
typedef struct {
  const ct_klt_feature *feats; /* sorted by id */
  int n_feats;
  const ct_frame *frame;
  ct_binmap *map;              /* filled on demand from frame */
  int width, height;
} ct_observation;

/* Everything a target step needs besides itself; scratch is the tracker's. */
typedef struct {
  const ct_params *p;
  ct_rng *rng;
  const ct_box *occluders; /* other targets' boxes: the occlusion areas O */
  int n_occluders;
  const uint32_t *taken;   /* feature ids other targets' corners hold */
  int n_taken;
  ct_pt *near;             /* scratch: observed corners near the target */
  int *near_index;
  int *zone_index;
  ct_hist_scratch *hist;
  float *box_scratch;      /* CT_HIST_BINS floats */
} ct_step_ctx;

/* Median of v[0..n), reordering v. */
float ct_median (float *v, int n);

/* Binary search of a feature id in the sorted feature array. */
const ct_klt_feature *ct_find_feature (const ct_observation *obs,
    uint32_t id);

bool ct_box_contains (const ct_box *b, float x, float y);
float ct_box_iou (ct_box a, ct_box b);
bool ct_in_occlusion (const ct_step_ctx *ctx, float x, float y);

/* Allocates a target slot's arrays for p; false on allocation failure. */
bool ct_target_alloc (ct_target *tg, const ct_params *p);
void ct_target_release (ct_target *tg);

/* Places the corners of a pending target (sec. 4.3) on this frame. */
void ct_target_init (ct_target *tg, const ct_observation *obs,
    ct_step_ctx *ctx);

/* Chooses each corner's branch of eq. 5 and updates its association. */
void ct_target_choose_proposals (ct_target *tg, const ct_observation *obs,
    ct_step_ctx *ctx);

/* One particle filter step of an active target. */
void ct_target_step (ct_target *tg, const ct_observation *obs,
    ct_step_ctx *ctx);

/* Moves a box with its corners: the median displacement and the median ratio
 * of pairwise distances of the corners marked in use (CT_SCALE_MIN_PAIRS
 * pairs at least for a scale change, of which scale_gain is applied; none
 * in use moves the box by the median of all). Robust to a minority of
 * corners that drift, as occluded or distracted ones do. */
ct_box ct_box_follow (ct_box box, const ct_pt *prev, const ct_pt *cur,
    const bool *use, int n, float scale_gain);

#define CT_SCALE_MIN_PAIRS 6

/* Fewer corners than this followed by KLT and the box coasts on its own last
 * velocity instead (an AR(2) on the box, as eq. 5 does for one corner). */
#define CT_BOX_MIN_FOLLOWED 1

#endif
