/* cornertrack internals, shared by the core's modules and by the tests that
 * check their mathematics. Not installed. */
#ifndef CT_PRIVATE_H
#define CT_PRIVATE_H

#include <stdbool.h>
#include <stddef.h>
#include <stdint.h>
#ifdef __SSE__
#include <xmmintrin.h>
#endif

#include "ct-box.h"
#include "ct-klt.h"
#include "ct-keymodel.h"
#include "ct-tracker.h"

#define CT_HIST_BINS 512 /* RGB 8x8x8, sec. 5 */

typedef struct {
  float x, y;
} ct_pt;

/* ---- box helpers (ct-box.c), beside the public ones of ct-box.h ---- */

static inline ct_pt
ct_box_centre (ct_box b)
{
  ct_pt c = { b.x + b.w / 2, b.y + b.h / 2 };
  return c;
}

/* Inline: the particles' loops test every corner of every particle. */
static inline bool
ct_box_contains (const ct_box *b, float x, float y)
{
  return x >= b->x && y >= b->y && x <= b->x + b->w && y <= b->y + b->h;
}

/* b with margin px added on every side. */
ct_box ct_box_grow (ct_box b, float margin);

/* The bounding box of n points, grown by margin. */
ct_box ct_box_bounds (const ct_pt *pts, size_t n, float margin);
/* The same over n points stride apart: one corner of every particle. */
ct_box ct_box_bounds_every (const ct_pt *pts, size_t n, size_t stride,
    float margin);

/* The share of a's area that b covers; 0 for an empty a. */
float ct_box_covered (ct_box a, ct_box b);

/* The share of b's area inside the frame; 0 for an empty box. */
float ct_box_visible_fraction (ct_box b, int width, int height);

/* True when b's centre lies inside the frame. */
bool ct_box_centre_inside (ct_box b, int width, int height);

/* True when the whole of b lies inside the frame. */
bool ct_box_inside (ct_box b, int width, int height);

/* Median of v[0..n), reordering v. */
float ct_median (float *v, int n);

/* ---- frame: colour bin map (ct-frame.c) ---- */

/* Each pixel's colour bin b(x) of eq. 3, filled on demand inside the regions
 * the targets need, so that every format gives the same histograms. Filling
 * goes by blocks of CT_BINMAP_BLOCK x CT_BINMAP_BLOCK pixels, each stamped
 * with the frame it was filled for, so that the regions of several targets
 * and steps cost each pixel one conversion a frame. Targets stepped on
 * several threads fill one map: a block's stamp is claimed atomically
 * (CT_BINMAP_FILLING), and a thread that needs a block being filled waits
 * for it. */
typedef struct {
  int width, height;
  uint16_t *bins;   /* width * height */
  _Atomic uint32_t *stamp; /* one per block, row-major; NULL: the map is
                            * complete */
  uint32_t frame;   /* the current frame's stamp, in 1..CT_BINMAP_FILLING-1 */
} ct_binmap;

/* Set on a block's stamp while one thread fills it. */
#define CT_BINMAP_FILLING 0x80000000u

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
 * fills the blocks there not yet filled since ct_binmap_new_frame(). Safe
 * from several threads at once. A map without stamps, its bins written by
 * the caller, counts as filled, and frame is not read. */
void ct_binmap_fill (ct_binmap *map, const ct_frame *frame, int x0, int y0,
    int x1, int y1);

/* ct_binmap_fill over box b, with a pixel of slack on each side: b may be
 * any size and lie anywhere, it is clamped to the map first. */
void ct_binmap_fill_box (ct_binmap *map, const ct_frame *frame, ct_box b);

/* Allocates bins and stamps for width x height; false on failure (the map
 * is then left as it was). */
bool ct_binmap_resize (ct_binmap *map, int width, int height);
void ct_binmap_release (ct_binmap *map);

/* Marks every block stale: the next fills convert the new frame. */
void ct_binmap_new_frame (ct_binmap *map);

/* ---- colour likelihood (ct-colour.c), eq. 3 and 9 ---- */

/* The most pixels a side of a patch's square holds: patch_radius is at
 * most 64. */
#define CT_PATCH_SIDE_MAX (2 * 64 + 1)

/* The largest side of a patch whose weights ct_hist_scratch keeps (a
 * radius of 16 at most; the default is 6): larger ones are weighed row by
 * row as they are read. */
#define CT_KERNEL_SIDE_MAX (2 * 16 + 1)

/* A reference's support: its bins of weight above 0, in bin order, and
 * for each of the 512 bins its place in that list. A bin outside it goes to
 * one of CT_HIST_SPILL places past the list, by its low bits: its sum meets
 * a root of 0, so it is summed and thrown away, and spreading the spilled
 * pixels keeps their adds from waiting on one another. */
#define CT_HIST_SPILL 8

typedef struct {
  uint16_t place[CT_HIST_BINS];
  float root[CT_HIST_BINS];   /* the reference's root at each place */
  int n;
} ct_hist_support;

/* Scratch for one patch histogram: its sums by place of the reference's
 * support, kept zero between uses, so that a pixel is one add at its bin's
 * place and eq. 9 reads only the support: no mark of the bins a pixel
 * touched (a bit a bin cost six instructions a pixel, half the loop;
 * docs/evaluation.md, "Eq. 3 by the reference's support"). */
typedef struct {
  float sums[CT_HIST_BINS + CT_HIST_SPILL];
  ct_hist_support support;
  /* ct_colour_likelihood's, in the first of its scratches: the columns of
   * each row of a patch's square that can weigh more than 0, for the
   * radius span_h (0 until computed). */
  float span_h;
  int span_lo[CT_PATCH_SIDE_MAX], span_hi[CT_PATCH_SIDE_MAX];
  /* Also in the first: the weights of a square centred on a whole pixel,
   * as eq. 9's cells are, for the radius kern_h (0 until computed) and
   * the square's edges kern_edge (x0, x1, y0, y1 less the centre). They
   * are the same for every such square, so they are computed once, not
   * for each: each row's weights above 0 lie in kern_lo..kern_hi, and
   * kern_total is their sum in the order a patch adds them. */
  float kern_h, kern_total;
  int kern_edge[4];
  int kern_lo[CT_KERNEL_SIDE_MAX], kern_hi[CT_KERNEL_SIDE_MAX];
  float kern[CT_KERNEL_SIDE_MAX * CT_KERNEL_SIDE_MAX];
} ct_hist_scratch;

/* The Epanechnikov profile k(r^2) = 1 - r^2 for r^2 < 1, else 0 (and for
 * a NaN): 1 - r^2 is positive exactly when r^2 < 1. As a maximum it is one
 * instruction, where the comparison compiled to a branch that a patch's
 * corners mispredict; SSE's maximum returns its second operand, 0, on a
 * NaN as the comparison does, so the values are the same bits. */
static inline float
ct_epanechnikov (float r2)
{
  float k = 1.0f - r2;
#ifdef __SSE__
  return _mm_cvtss_f32 (_mm_max_ss (_mm_set_ss (k), _mm_setzero_ps ()));
#else
  return k > 0.0f ? k : 0.0f;
#endif
}

/* Eq. 3: the kernel-weighted, normalised histogram of the patch of radius h
 * centred at (cx, cy), written densely into out[512]. Pixels outside the
 * frame are left out; an empty patch gives all zeros. */
void ct_patch_histogram (const ct_binmap *map, float cx, float cy, float h,
    float *out);

/* Bhattacharyya coefficient between the patch at (cx, cy) and a reference
 * given as the square roots of its 512 bins (ct_hist_sqrt), using scratch
 * (left zeroed). */
double ct_patch_bhattacharyya (const ct_binmap *map, float cx, float cy,
    float h, const float *sqrt_ref, ct_hist_scratch *scratch);

/* Replaces each of the 512 bins of hist by its square root. */
void ct_hist_sqrt (float *hist);

/* Divides the 512 bins of hist by total, when total is positive. */
void ct_hist_normalise (float *hist, float total);

/* Bhattacharyya coefficient sum_u sqrt(p_u q_u) of two dense histograms. */
double ct_bhattacharyya (const float *p, const float *q);

/* Eq. 9: the mean Bhattacharyya coefficient over the visible corners of one
 * particle; sqrt_refs holds n reference histograms as square roots
 * (ct_hist_sqrt), scratch three histograms' (the patches are read in
 * threes). Returns the count of visible corners in *n_visible; 0 visible gives 0. */
double ct_colour_likelihood (const ct_binmap *map, const ct_pt *corners,
    const bool *visible, int n, float h, const float *sqrt_refs,
    ct_hist_scratch *scratch, int *n_visible);

/* The coefficients of the n patches centred at centres against one
 * reference (as square roots), into out[n]: ct_patch_bhattacharyya's, read
 * three at a time. */
void ct_patch_coefficients (const ct_binmap *map, const ct_pt *centres,
    int n, float h, const float *sqrt_ref, ct_hist_scratch *scratch,
    double *out);

/* ---- eq. 9 for all of a target's particles (ct-particle-colour.c) ---- */

/* Cells a pixel holds on each axis, where eq. 9 centres a corner's patch
 * for every particle that lands in the cell: whole pixels, a patch's
 * centre moved by half a pixel at most on each axis. Halves cost the
 * filters 13% more instructions for no accuracy the whole set measures
 * (docs/evaluation.md, "Eq. 9 once a cell of a whole pixel"). */
#define CT_CELLS_PER_PX 1

/* What ct_particles_colour reads and writes, for up to the n_particles and
 * n_corners it was allocated for; the table is kept empty between uses. */
typedef struct {
  bool *visible;      /* in: particle m's corner i at m * n + i */
  double *colour;     /* out: each particle's eq. 9 */
  int *n_visible;     /* out: each particle's visible corners */
  /* A corner's distinct cells (CT_CELLS_PER_PX to a pixel's side): an
   * open-addressing table from a cell's coordinates to its index, each
   * cell's centre, slot and coefficient, and each particle's cell. */
  int mask;
  uint64_t *keys;
  int *cell_of_slot, *slots, *cell_of;
  ct_pt *centres;
  double *coef;
  void *block;        /* the one allocation the arrays share */
} ct_colour_cells;

/* An empty slot's key: the cell (INT32_MIN, INT32_MIN)'s, which no centre
 * falls in (the cell (-1, -1), all bits set, is one). */
#define CT_CELL_EMPTY (UINT64_C (1) << 63 | UINT64_C (1) << 31)

bool ct_colour_cells_alloc (ct_colour_cells *c, int n_particles,
    int n_corners);
void ct_colour_cells_release (ct_colour_cells *c);

/* Eq. 9 for each of np particles of n corners (particle m's corner i at
 * particles[m * n + i]) over its corners c->visible marks, into c->colour
 * and c->n_visible, as ct_colour_likelihood computes one particle's, but
 * with each corner's patch centred on its cell (CT_CELLS_PER_PX): the
 * patch of a cell is read once, however many particles land in it. */
void ct_particles_colour (const ct_binmap *map, const ct_pt *particles,
    int np, int n, float h, const float *sqrt_refs, ct_colour_cells *c,
    ct_hist_scratch *scratch);

/* ---- box-level colour search (ct-meanshift.c) ---- */

/* The box's Epanechnikov-weighted histogram with the colours of the ring
 * margin px around it weighted down as kind says (ct_colour_model; both:
 * as background); scratch holds 512 floats. */
void ct_box_model (const ct_binmap *map, ct_box b, float margin,
    ct_colour_model kind, float *model, float *scratch);

/* ct_box_model, and where surround is not NULL the object-surround model
 * into it too, from the same two histograms (colour_model both). */
void ct_box_models (const ct_binmap *map, ct_box b, float margin,
    ct_colour_model kind, float *model, float *surround, float *scratch);

/* The box's Epanechnikov-weighted histogram over the ellipse inscribed in
 * it, added to hist (not normalised); returns the sum of the weights. An
 * ellipse of four times CT_SEARCH_SAMPLES pixels or more is read on a grid
 * (ct-meanshift.c says why). */
float ct_box_histogram (const ct_binmap *map, ct_box b, float *hist);

/* The grid ct_box_histogram reads b's ellipse on: every step-th pixel of
 * every step-th row, the step leaving about CT_SEARCH_SAMPLES of its
 * pixels; 1 (every pixel) under four times that. */
int ct_box_grid_step (ct_box b);

/* The normalised histogram of the ring between b and b grown by margin on
 * every side, every pixel counted alike: the background of ct_box_model. */
void ct_ring_histogram (const ct_binmap *map, ct_box b, float margin,
    float *hist);

/* Bhattacharyya coefficient between the box's histogram and model. */
double ct_box_similarity (const ct_binmap *map, ct_box b, const float *model,
    float *scratch);

/* Mean shift of start's centre towards model, at most max_iterations steps
 * and max_shift px on each axis; the box keeps its size. *rho_start and
 * *rho: the coefficients at start (from the first step's histogram) and at
 * the result. On return scratch holds the result's normalised histogram,
 * and start_hist, unless NULL, start's (512 floats each), for a caller
 * that weighs the two against another model. Each box visited is filled
 * from frame first, so that only the blocks the search reaches are
 * converted (ct_binmap_fill). */
ct_box ct_mean_shift (ct_binmap *map, const ct_frame *frame, ct_box start,
    const float *model, int max_iterations, float max_shift, float *scratch,
    double *rho_start, double *rho, float *start_hist);

/* Mean-shift steps at most per frame; it stops earlier once a step moves the
 * box less than half a pixel. */
#define CT_MEAN_SHIFT_STEPS 20

/* The gain in Bhattacharyya coefficient a shift must make for the box to
 * move: less is the noise of a histogram over a moving box, and would take
 * a box its corners hold well off them. */
#define CT_SEARCH_GAIN_MARGIN 0.01

/* The pixels a box's histogram reads at least: the coefficient of a
 * histogram of n samples over B bins is low by about (B - 1) / 8n, and n
 * of (512 - 1) / (8 x CT_SEARCH_GAIN_MARGIN), 6388, keeps that under the
 * margin a shift must gain. */
#define CT_SEARCH_SAMPLES 6400

/* ---- shape likelihood (ct-shape.c), eq. 6-8 ---- */

/* Eq. 6: s = sum_j exp(-|z_j - x|^2 / scale^2) over the observed corners. */
double ct_shape_s (ct_pt x, const ct_pt *z, int n_z, double scale);

/* The observed corners beyond which eq. 6's terms are skipped: farther
 * than this many scale units on either axis from x, exp(-d^2) is below
 * 1e-11 of a match. */
#define CT_SHAPE_REACH 5.0

/* Eq. 6 for each of the n corners of np particles (particle m's at
 * particles[m * n ...]) into s[m * n + i]: the same values ct_shape_s gives
 * against all n_z observed corners z, but each corner measured against
 * those near its own particles only (near holds n_z points of scratch).
 * A corner's particles lie within a few sigma of one another, and the
 * observations beyond CT_SHAPE_REACH of all of them, skipped by
 * ct_shape_s anyway, are left out; the rest are summed in the same order.
 * The pixel added to the reach covers the bounds' float rounding. */
void ct_shape_sums (const ct_pt *particles, int np, int n, const ct_pt *z,
    int n_z, double scale, ct_pt *near, double *s);

/* Eq. 7 and 8: exp(-V) with V = sum over visible i of (s_i - 1)^2, from
 * each corner's s_i of eq. 6. */
double ct_shape_likelihood_of (const double *s, const bool *visible, int n);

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

/* The branch of eq. 5 a corner takes this frame (ct_corner_mode: KLT,
 * AR2, OCCLUDED, whose draw is AR2's, or REASSOCIATED), and its Gaussian. */
typedef struct {
  ct_corner_mode mode;
  float mx, my; /* added to x_{k-1} (KLT, AR2, OCCLUDED) or absolute
                 * (REASSOCIATED: the new feature's position) */
  float var;    /* per coordinate */
} ct_corner_proposal;

/* Draws one corner from its proposal into out and adds log q of the draw
 * to *log_q, unless log_q is NULL: a log a corner is most of a draw's
 * cost, and only proposal_correction reads it. */
void ct_proposal_draw (const ct_corner_proposal *pr, ct_pt prev,
    ct_rng *rng, ct_pt *out, double *log_q);

/* log of the 2-D isotropic Gaussian density N(d; 0, var I) at offset d. */
double ct_log_gauss2 (double dx, double dy, double var);

/* True when the proposal jumps to a feature instead of moving from x_{k-1}:
 * the prior's window does not bound it. */
static inline bool
ct_proposal_jumps (const ct_corner_proposal *pr)
{
  return pr->mode == CT_MODE_REASSOCIATED;
}

/* The uniform windowed prior of eq. 1: true when every corner that does not
 * jump to a feature moved at most window px. */
bool ct_prior_inside (const ct_pt *prev, const ct_pt *cur,
    const ct_corner_proposal *pr, int n, double window);

/* ---- the ground plane (ct-ground.c) ---- */

/* The sums of the first boxes' centre rows y, heights h and log aspects
 * (width over height), and what they give: the line (ct_ground_fit), if
 * any, and the geometric mean aspect. */
typedef struct {
  double n, sy, sh, syy, syh, shh, slog_aspect;
  bool plane;
  double slope, intercept, aspect;
} ct_ground;

void ct_ground_reset (ct_ground *g);
/* Adds an object's first box, unless it meets the edge of a frame of
 * width x height. */
void ct_ground_add (ct_ground *g, ct_box first, int width, int height);
/* The line h = slope y + intercept through the first boxes, when at least
 * three give a slope positive at the 5% level (one-sided t test). */
bool ct_ground_fit (const ct_ground *g, double *slope, double *intercept);
/* A box about box's centre, as tall as the line of the boxes added so far
 * gives there for the object whose first box was first, and as wide as
 * the first boxes' mean aspect makes it; box itself without a line. */
ct_box ct_ground_box (const ct_ground *g, ct_box box, ct_box first);

/* ---- targets (ct-target.c) ---- */

/* What a corner is associated with, across frames. */
typedef struct {
  uint32_t feature;  /* associated KLT feature id, 0 for none */
  int lost_frames;   /* k - k_lost: frames without an associated feature */
  float vx, vy;      /* last KLT displacement, v_{k-1}(i) T of eq. 5, less
                      * the camera's motion then: the corner's own */
  bool has_motion;   /* vx, vy were measured (the corner was followed) */
} ct_corner_assoc;

typedef enum {
  CT_TARGET_FREE,
  CT_TARGET_PENDING, /* waiting for a frame to place its corners */
  CT_TARGET_ACTIVE
} ct_target_phase;

/* One target slot; every array is allocated once, for n_particles and
 * n_corners. */
typedef struct {
  ct_target_phase phase;
  uint32_t id;
  ct_box box;        /* current box; for a pending target, the initial one */
  ct_rng rng;        /* its own stream: the same draws on any thread */

  /* The particle filter (ct-particles.c). */
  ct_pt *particles;  /* n_particles * n_corners */
  ct_pt *spare;      /* the same size, for proposals and resampling */
  double *logw;      /* log weights between steps */
  double *w;         /* normalised weights */
  double *logw_free; /* this step's log weights before the prior's window,
                      * for when the window rejects every particle */
  double *logq;      /* log q of each particle's last draw */
  int *index;        /* max (n_particles, n_corners) */
  ct_pt *est;        /* n_corners: x*_k */
  ct_pt *prev;       /* n_corners: x*_{k-1}, for the box update */
  int resamples;     /* resampling steps so far, for tests */

  /* The corners (ct-associate.c). */
  ct_corner_assoc *assoc;
  ct_corner_proposal *proposal;
  ct_corner *published; /* n_corners: what ct_track.corners points at */
  bool *visible;     /* n_corners scratch: outside every occlusion area */
  bool *followed;    /* n_corners scratch: moved by KLT this frame */

  /* Appearance. */
  float *ref;        /* n_corners * 512: H*_{k-1}, colour reference, as
                      * the square roots of its bins (ct_hist_sqrt) */
  float *model;      /* 512: the whole box's colour, for the box search */
  float *surround;   /* 512, colour_model both: the object-surround model
                      * that must allow a shift against followed corners
                      * or beside another target */
  double box_rho;    /* the box search's coefficient, -1 when it did not run */
  ct_pt proposed;    /* the shift the box search proposed last frame, (0, 0)
                      * where it proposed none */
  ct_pt search_offset; /* the box search's own offset from its target
                        * (ct_target_measure_search_offset) */
  ct_keymodel keys;  /* its first box's keypoints (keypoint_recovery) */

  float box_vx, box_vy; /* the box's last measured motion, px per frame,
                         * less the camera's */
  float confidence;
  ct_track_state state;
  int age, since_confident, lost_streak;
  bool duplicate;       /* on the same object as a better-matching target */
  int duplicate_streak;

  /* Detections (ct-detections.c). */
  bool tentative;    /* started by a detection, not yet confirmed: not
                      * published */
  int hits;          /* detections matched so far */
  int misses;        /* detection frames since the last match */
  bool reid_pending; /* confirmed and not yet compared with the lost tracks
                      * (ct-reid.h) */
  /* The box and its motion when the target was last seen (tracking, and
   * matched by the last detection frame), unseen frames ago: what a lost
   * target is re-identified from, as its own box drifts once lost. */
  ct_box seen_box;
  float seen_vx, seen_vy;
  int unseen;

  ct_box first;      /* its box when it was added: its size for the ground
                      * plane (ct-ground.c) */
  bool grounded;     /* first has been offered to the ground plane */

  double step_ms;    /* its last step's time: the pool takes the dearest
                      * first (ct-tracker.c) */
} ct_target;

/* The last detection frame did not see it: the track is lost to the
 * detector whatever its corners do (SORT reports only matched tracks), and
 * the detector's to find again. */
static inline bool
ct_target_missed (const ct_target *tg)
{
  return tg->misses > 0;
}

/* The frame as every target sees it in one step. */
typedef struct {
  const ct_klt_feature *feats; /* sorted by id */
  int n_feats;
  const ct_frame *frame;
  ct_binmap *map;              /* filled on demand from frame */
  int width, height;
  ct_pt camera;                /* the camera's motion this frame, px
                                * (ct_camera_refine); 0 when off */
  ct_pt dominant;              /* the image's dominant motion, camera's
                                * estimate, which the figure/ground test
                                * takes for the background's; 0 when
                                * figure_ground is off */
} ct_observation;

/* Fewer features than this share the image's motion and its coarse
 * estimate stands alone: the figure/ground test's own minimum. */
#define CT_CAMERA_MIN_FEATURES 3

/* The camera's motion: the median displacement of the tracked features
 * whose motion lies within tolerance px of coarse, the phase correlation's
 * estimate (ct_klt_global_motion), which picks the motion most of the image
 * shares but is good to a coarse pixel only. scratch holds 2 * n_feats
 * floats. */
ct_pt ct_camera_refine (const ct_klt_feature *feats, int n_feats,
    ct_pt coarse, float tolerance, float *scratch);

/* The camera's motion between klt's last two frames into *out: its phase
 * correlation refined on its features (ct_klt_features), within one pixel
 * of the level the correlation ran on. scratch as ct_camera_refine's. */
ct_status ct_camera_motion (ct_klt *klt, float *scratch, ct_pt *out,
    ct_error *err);

/* Everything a target step needs besides itself; scratch is the thread's. */
typedef struct {
  const ct_params *p;
  ct_rng *rng;             /* the target's own */
  ct_box *occluders;       /* other targets' boxes: the occlusion areas O */
  int n_occluders;
  const uint32_t *taken;   /* feature ids other targets' corners hold */
  int n_taken;
  ct_pt *near;             /* scratch: observed corners near the target */
  int *near_index;
  int *zone_index;
  ct_hist_scratch *hist;   /* three */
  ct_colour_cells *cells;  /* scratch: eq. 9 for all the particles */
  float *box_scratch;      /* 2 * CT_HIST_BINS floats */
  ct_pt *near_corner;      /* scratch: the observed corners near one
                            * corner's particles */
  double *shape_s;         /* scratch: eq. 6 per particle and corner */
} ct_step_ctx;

/* Allocates a target slot's arrays for p; false on allocation failure. */
bool ct_target_alloc (ct_target *tg, const ct_params *p);
void ct_target_release (ct_target *tg);

/* Starts tg tracking at box, still: its corners placed by the box's zones
 * (sec. 4.3) on this frame's features, with the Gaussian prior around them
 * and their colour references; its confidence the share that found a
 * feature. The first frame and a recovery both start so. */
void ct_target_start_at (ct_target *tg, const ct_observation *obs,
    ct_step_ctx *ctx, ct_box box);

/* Places the corners of a pending target (sec. 4.3) on this frame. */
void ct_target_init (ct_target *tg, const ct_observation *obs,
    ct_step_ctx *ctx);

/* One frame of an active target after ct_target_choose_proposals: the
 * particle filter, the box, its colour search and the track state. Reads
 * no other target, so that targets step in parallel. */
void ct_target_step (ct_target *tg, const ct_observation *obs,
    ct_step_ctx *ctx);

/* Copies the estimate and each corner's mode into tg->published. */
void ct_target_publish_corners (ct_target *tg, int n);

/* keypoint_recovery (ct-recover.c): a lost target's consensus among this
 * frame's n keypoints, taken when it lies within the target's width across
 * and its height up or down per frame unseen of its last seen box (an
 * ellipse), overlaps no tracked target of the n_slots in all past
 * duplicate_iou, and matches the box's colour model by colour_hold at
 * least; its box then moves there, its corners are placed again and it
 * tracks. True when it moved. */
bool ct_target_recover (ct_target *tg, const ct_observation *obs,
    ct_step_ctx *ctx, const ct_keypoint *kps, int n, ct_recover_scratch *s,
    const ct_target *all, int n_slots);

/* The window ct_target_recover's keypoints are searched in: every box whose
 * centre it accepts. */
ct_box ct_recover_window (const ct_target *tg);

/* ---- association (ct-associate.c), the choice of eq. 5's branch ---- */

/* A feature a corner may take: tracked, or detected this frame. */
bool ct_feature_live (const ct_klt_feature *f);

/* Binary search of a feature id in the sorted feature array. */
const ct_klt_feature *ct_find_feature (const ct_observation *obs,
    uint32_t id);

/* True when (x, y) lies in another target's box, an occlusion area O. */
bool ct_in_occlusion (const ct_step_ctx *ctx, float x, float y);

/* Whether another target's box (ctx->occluders) reaches b's ring of
 * margin px: b is beside that target, the likeliest look-alike the colour
 * search meets and what hides a lost box or took it over (the keypoint
 * search). */
bool ct_beside_another (const ct_step_ctx *ctx, ct_box b, float margin);

/* Moves the occlusion areas that reach region to the front of
 * ctx->occluders and returns their count: a point of region lies in an
 * occlusion area exactly when it lies in one of those. */
int ct_occluders_reaching (ct_step_ctx *ctx, ct_box region);

/* True when (x, y) lies in one of the first n boxes. */
bool ct_in_boxes (const ct_box *boxes, int n, float x, float y);

/* True when a corner of tg (its first n) or of another target holds id. */
bool ct_feature_taken (const ct_target *tg, int n, const ct_step_ctx *ctx,
    uint32_t id);

/* How far two motions may differ and still be alike, the one moving at
 * speed px a frame: reassoc_motion, or motion_ratio of the speed. */
double ct_alike_tolerance (const ct_params *p, double speed);

/* Chooses each corner's branch of eq. 5 into tg->proposal and updates its
 * association. */
void ct_target_choose_proposals (ct_target *tg, const ct_observation *obs,
    ct_step_ctx *ctx);

/* ---- the particle step (ct-particles.c), eq. 1, 2 and sec. 4.3 ---- */

/* Draws every particle from tg->proposal, weighs it (eq. 1 with eq. 10),
 * estimates x*_k into tg->est and resamples when it spreads. */
void ct_particles_step (ct_target *tg, const ct_observation *obs,
    ct_step_ctx *ctx);

/* Sets every particle's weight to 1 / n_particles. */
void ct_particles_reset_weights (ct_target *tg, int n_particles);

/* Fills the bin map around n points, with room for patches of radius h. */
void ct_fill_bins_around (const ct_observation *obs, const ct_pt *pts,
    size_t n, float h);

/* ---- the box (ct-follow.c) ---- */

/* Moves a box with its corners: the median displacement and the median ratio
 * of pairwise distances of the corners marked in use (CT_SCALE_MIN_PAIRS
 * pairs at least for a scale change, of which scale_gain is applied; none
 * in use moves the box by the median of all). Robust to a minority of
 * corners that drift, as occluded or distracted ones do. */
ct_box ct_box_follow (ct_box box, const ct_pt *prev, const ct_pt *cur,
    const bool *use, int n, float scale_gain);

#define CT_SCALE_MIN_PAIRS 6

/* The target's box after its particle step: it follows the corners KLT
 * followed (tg->followed), or coasts on its last velocity when fewer than
 * CT_BOX_MIN_FOLLOWED were. Returns how many were followed. */
int ct_target_follow_box (ct_target *tg, const ct_params *p, ct_pt camera);

/* Fewer corners than this followed by KLT and the box coasts on its own last
 * velocity instead (an AR(2) on the box, as eq. 5 does for one corner). */
#define CT_BOX_MIN_FOLLOWED 1

/* A box with less of itself inside the image than this is lost, and not
 * searched for by colour. */
#define CT_BOX_VISIBLE_MIN 0.25f

/* ---- the box's colour search (ct-colour-search.c) ---- */

/* With this many corners followed by KLT, the corners hold the box:
 * colour_search `lost` does not search, and `always` takes a shift only
 * where the frame before's search proposed one the same way (and, with
 * colour_model both, the surround model matches the shifted box no
 * worse). */
#define CT_SEARCH_HELD 2

/* Mean shift of tg's box towards tg->model, when ct_params.colour_search
 * asks for it given followed corners, from the box and, on a poor match,
 * also from last (the box of the frame before); on a better match the box,
 * the corners and their particles move together, unless the corners hold
 * the box (CT_SEARCH_HELD) and the search of the frame before did not
 * propose a shift the same way, or, with tg->surround, the corners hold
 * the box or another target's box (ctx->occluders) reaches its ring and
 * the surround model matches the shifted box worse. Where neither holds,
 * the search runs from the box moved by tg->search_offset, and the box goes
 * to where it settles less that offset. Sets tg->box_rho and
 * tg->proposed. */
void ct_target_search_box (ct_target *tg, const ct_observation *obs,
    ct_step_ctx *ctx, ct_box last, int followed);

/* Sets tg->search_offset where tg->box is the truth (its first frame, or
 * where the keypoint search placed it): where mean shift settles from it
 * towards tg->model, less the box, in its width and height. Ning et al.'s
 * weights keep the target's colours that its ring lacks, and where those
 * lie off the box's centre, the search's fixed point lies off it too.
 * (0, 0) without a search or when whole, the box before clipping, is not
 * wholly in the frame. */
void ct_target_measure_search_offset (ct_target *tg,
    const ct_observation *obs, ct_step_ctx *ctx, ct_box whole);

/* Blends the box's current colour into tg->model by
 * ct_params.model_update, after the step has set tg->state and
 * tg->box_rho. */
void ct_target_update_model (ct_target *tg, const ct_observation *obs,
    ct_step_ctx *ctx);

#endif
