/* cornertrack: the tracker's parameters, with the paper's defaults.
 *
 * Section numbers and equations refer to Dore, Beoldo and Regazzoni,
 * "Multitarget Tracking with a Corner-based Particle Filter". Where the paper
 * fixes a value the default is the paper's; where it leaves one open, the
 * comment says what we chose and why. */
#ifndef CT_PARAMS_H
#define CT_PARAMS_H

#include <stddef.h>

#include "ct-error.h"
#include "ct-klt.h"

#ifdef __cplusplus
extern "C" {
#endif

/* The most threads ct_params.n_threads may ask for. */
#define CT_MAX_THREADS 64
/* The most corners ct_params.n_corners may ask for. */
#define CT_MAX_CORNERS 32

typedef enum {
  CT_ESTIMATE_MMSE, /* weighted mean of the particles (the paper's) */
  CT_ESTIMATE_MAP   /* the particle of highest weight */
} ct_estimate;

/* The box-level colour search (not in the paper; lib/ct-meanshift.c). */
typedef enum {
  CT_COLOUR_SEARCH_OFF,    /* the box moves with its corners only */
  CT_COLOUR_SEARCH_LOST,   /* mean shift when fewer than two corners were
                            * followed, where the box would only coast */
  CT_COLOUR_SEARCH_ALWAYS  /* mean shift from the corners' box every frame;
                            * while two corners or more are followed, a
                            * shift is taken only when the frame before's
                            * search proposed one the same way */
} ct_colour_search;

/* What the colour search's model weighs down (ct_params.colour_model). */
typedef enum {
  CT_COLOUR_MODEL_BACKGROUND, /* the ring's colours, by their share of it:
                               * Ning et al.'s corrected background-weighted
                               * histogram (2012) */
  CT_COLOUR_MODEL_SURROUND,   /* each colour by the posterior that a pixel
                               * of it lies in the box rather than its ring:
                               * Possegger et al.'s object-surround model
                               * (2015) */
  CT_COLOUR_MODEL_BOTH        /* the background model's search, and a
                               * shift against followed corners
                               * (CT_SEARCH_HELD), or beside another
                               * target, only where the surround model
                               * matches no worse */
} ct_colour_model;

/* How targets start without a detector (ct_params.auto_init). */
typedef enum {
  CT_AUTO_INIT_OFF,   /* only from the caller and from detections */
  CT_AUTO_INIT_MOTION /* from features that move unlike the camera */
} ct_auto_init;

typedef struct {
  /* Corners per target, nx/2 in the paper: 8 (a 16-dimensional state).
   * 1..32. */
  int n_corners;
  /* Particles per target: 160 as in sec. 5. 1..4096. */
  int n_particles;
  /* Shape weight of eq. 10; beta = 1 - alpha weighs colour. The paper leaves
   * it open; 0.2, because the shape cue counts any observed corner, the
   * occluder's too, and so pulls an occluded target towards its occluder
   * (measured in docs/parameters.md). [0, 1]. */
  double alpha;
  /* Standard deviation sigma_k(i) of the proposal of eq. 5, px. Open in the
   * paper; 1.0 px is about a KLT window's localisation error. (0, 50]. */
  double sigma;
  /* Tra of eq. 5: frames a corner may stay unassociated before it is
   * re-associated. Open in the paper; 5 frames (0.2 s at 25 fps) spans a
   * short KLT dropout. 1..1000. */
  int tra;
  /* Radius h of the colour patch of eq. 3, px. Open in the paper; 6 px keeps
   * a patch local to one corner at CIF resolution. 1..64. */
  double patch_radius;
  /* Distance unit of eq. 6, px: the paper writes exp(-d^2) with d in pixels,
   * which is 1.0. (0, 50]. */
  double shape_scale;
  /* Re-association search radius, in units of sigma (sec. 4.1: "an area
   * proportional to sigma"). Open in the paper; 8 sigma. (0, 100]. */
  double reassoc_radius;
  /* Largest difference, px per frame, between a feature's motion and the
   * target's median motion for the two to count as similar: a candidate for
   * re-association must be within it, and a followed feature outside it is
   * treated as a KLT failure (a distractor, such as a window half covered by
   * an occluder). 0.75 px: above the 0.5 px a 90-degree turn in 100 frames
   * gives a corner 30 px from the centre, below the slowing of a half
   * covered window. (0, 100]. */
  double reassoc_motion;
  /* The motion tolerance above grows with the target's speed: it is at least
   * this fraction of the target's median motion, as limbs move unlike the
   * torso by about a third of a walker's speed (docs/parameters.md); a rigid
   * slow object keeps reassoc_motion. [0, 1]; 0.35. */
  double motion_ratio;
  /* Not in the paper. 1: the target's motion is taken from the followed
   * corners that move unlike the background (the image's dominant motion,
   * where a ring of region_margin around the box shows three tracked
   * features or more), when there are two or more and they are a quarter
   * of the followed corners at least; static background corners inside a
   * loose box then fail the motion test above instead of holding the box
   * still. 0: the median of all followed corners (docs/parameters.md). */
  int figure_ground;
  /* Not in the paper. 1: the camera's motion in each frame (the phase
   * correlation of a coarse pyramid level, refined on the tracked features
   * that share it) is added to the AR(2) branch of eq. 5 and to a coasting
   * box, whose own last motion excludes the camera's of its frame; a lost
   * corner under a shaking or panning camera then moves with the image.
   * 0, the default: eq. 5 as written, the last motion alone. Over eight
   * seeds 1 raises the mean success AUC by 0.013, all of it deer's (+0.16),
   * while six sequences lose up to 0.024 (docs/parameters.md). */
  int camera_motion;
  /* Not in the paper. 1, the default: a lost target is sought by the ORB
   * keypoints of its first box as a listed track, matched and voted for as
   * in CMT (Nebehay and Pflugfelder, CVPR 2015), within its width across
   * and its height up or down per frame lost of where it was last tracked;
   * a consensus whose box also matches the colour model by colour_hold
   * moves it there and places its corners again. One lost target is
   * sought a frame, in turn; not one whose box lies within region_margin
   * of another target's, which hides it or which it has slid onto; a
   * track its detector misses (ct_tracker_process_detections) is left to
   * the detector. 0: a lost target coasts. Over eight seeds 1 lifts deer
   * from 0.366 to 0.504 and changes no other sequence (docs/parameters.md). */
  int keypoint_recovery;
  /* Resampling threshold (sec. 4.3) on the estimate's spread: the weighted
   * RMS distance, px, of the particles' corners from the estimate. Open in
   * the paper; 2.0 px, about twice the per-frame spread a proposal of
   * sigma 1 adds. 0 resamples every frame. [0, 1000]. */
  double resample_threshold;
  /* Extra half-width of the uniform prior window of eq. 1, in units of sigma,
   * added to the largest KLT displacement (sec. 4.2): without it a still
   * target has a window of zero size. [0, 100]. */
  double window_margin;
  /* 1 divides each weight by the proposal density q as eq. 1 writes; 0, the
   * default, leaves it out: with 8 corners q spans several orders of
   * magnitude across 160 particles, and the division hands the weight to the
   * most scattered particle (docs/parameters.md, test-scenes). */
  int proposal_correction;
  ct_estimate estimate;

  /* Not in the paper: the box-level colour search. The box's colour, a
   * background-weighted RGB 8x8x8 histogram of the first box, is sought by
   * mean shift from where the corners put the box; when it matches better
   * there, the box, the corners and their particles move together. On the
   * real sequences of docs/evaluation.md it is what keeps a box on a target
   * KLT cannot follow (motion blur, a smooth ball) or on a walker whose box
   * holds more background corners than his own. Default ALWAYS. */
  ct_colour_search colour_search;
  /* How the search's model weighs down the colours of a ring around the
   * first box. BACKGROUND keeps a box off background seen inside the first
   * box; SURROUND keeps the colours a target shares with its surroundings,
   * and holds it better among look-alikes; neither wins on every sequence
   * of docs/evaluation.md. BOTH (the default) searches with the background
   * model and, while KLT follows the target or another target's box
   * reaches its ring, refuses a shift the surround model matches worse
   * (docs/parameters.md, "Both models by default, and the ground plane"). */
  ct_colour_model colour_model;
  /* A target whose corners are lost (lost_fraction) stays tracking while the
   * colour search matches its box at least this well (Bhattacharyya
   * coefficient). [0, 1]; 0.6, inside the range where the real sequences
   * do not depend on it (docs/evaluation.md). */
  double colour_hold;
  /* Share of each frame's box colour that the box's model takes while the
   * track holds (tracking, and its box matching the model at least
   * colour_hold, whole inside the image with its ring): the model update of
   * Nummiaro, Koller-Meier and Van Gool (2003), so that the model follows a
   * target whose look changes slowly. 0 keeps the first box's model for
   * ever. [0, 1]; 0.01, chosen leaving one sequence out
   * (docs/parameters.md). */
  double model_update;
  /* Fraction of the scale change measured on the corners (the median ratio
   * of pairwise distances, six pairs at least) applied to the box each
   * frame. 1 is the rectangle following its corners; on real video the
   * measure drifts upwards (docs/parameters.md), so the default damps it.
   * [0, 1]; 0.25. */
  double scale_gain;
  /* Not in the paper. 1, the default: with three first boxes or more whose
   * height grows downwards in the image beyond chance (a still camera
   * looking down on a ground plane, as in surveillance; a one-sided t test
   * at 5% on the line of height against centre row), a published box not
   * sized by a detection takes the height the line gives at its centre,
   * in the proportion of its own first box, and the mean aspect of the
   * first boxes. Walkers that shrink as they walk away keep matching their
   * boxes, and one who came in half in view or mid-stride gets a walker's
   * width. The tracker's own box is unchanged. 0: published boxes are the
   * tracker's. Single targets are never changed (docs/parameters.md, "Both
   * models by default, and the ground plane", "The first boxes' aspect in
   * published boxes"). */
  int perspective;
  /* Two tracks whose boxes overlap by more than this IoU are not both
   * seen: one has converged on the other's object, or stands behind it.
   * The one whose colour matches its own model less is lost while they
   * overlap, and dropped after lost_timeout such frames. Not in the paper,
   * where nothing stops two targets from converging on one person once one
   * has lost its own. (0, 1]; 1 turns it off; 0.2, chosen by leaving one
   * sequence out (docs/parameters.md). */
  double duplicate_iou;

  /* Track management, not in the paper. */
  int max_targets;          /* 1..1024; default 64 */
  /* A target is lost when fewer than this fraction of its visible corners
   * follow a tracked feature. [0, 1]; 0.25. */
  double lost_fraction;
  /* A lost target is dropped after this many consecutive lost frames,
   * unless it is the tracker's only target (it is then kept, reported
   * lost). 0..100000; 25 (1 s at 25 fps). */
  int lost_timeout;
  /* Confidence at or above which a frame counts as confident. [0, 1]; 0.4 */
  double confident_threshold;
  /* New KLT features are searched only in target boxes grown by this margin,
   * px, so that detection cost follows the targets; within it of another
   * target's box, a box is beside that target (the colour search, the
   * keypoint search). [0, 1000]; 16. */
  double region_margin;
  /* Detections (ct_tracker_process_detections), not in the paper. A new
   * track is tentative, and not published, until this many detections in
   * all have matched it, the one that started it included (SORT's min_hits,
   * DeepStream's probation). 1..1000; 3. */
  int probation;
  /* A detection matches a track when the IoU of their boxes (the track's
   * moved by its last motion) is at least this: SORT's gate. (0, 1]; 0.3. */
  double detection_iou;
  /* Share of the way a matched track's box moves towards its detection,
   * position and size: 1 takes the detection's box, 0 ignores it. The
   * detector's box is noisy and the corners' is late; half of each. [0, 1];
   * 0.5. A match whose IoU is under 0.5, where the MOT measures stop
   * counting the track as on its object, redraws the corners inside the
   * detection instead. */
  double detection_gain;
  /* Re-identification, not in the paper. A listed track that is lost keeps
   * its last box, motion and colour model for this many frames; a new track
   * confirmed within them, whose box's colour matches one at least
   * colour_hold (the Bhattacharyya coefficient of the box models) where
   * that one's last motion can have taken it, takes that one's id instead
   * of a new one. So does a new track over a listed track the detector no
   * longer sees, which then ends. 0 turns it off. 0..100000; 50 (2 s at
   * 25 fps). */
  int reid_timeout;
  /* Not in the paper's experiments, its own suggestion (sec. 4.3). MOTION:
   * every 5th frame, a KLT pass of its own follows the whole frame's
   * features from the 5th frame before; those that moved, relative to the
   * camera (the image's dominant motion), by more than twice
   * klt.fb_threshold are linked when their LK windows overlap and their
   * motions agree within the same, and a linked group of n_corners / 2
   * features or more is a candidate box (their bounds, grown by half a
   * window, then over the pixels around it, up to its own size past it,
   * that changed with it across the last three searched frames, the
   * camera's motion taken out). Candidates are matched to the tentative
   * targets they start like detections (probation, detection_iou): a group that persists over
   * probation searches, and that no live target's box holds half of,
   * becomes a listed target. Only frames without detections search. For
   * moving cameras, where background subtraction cannot work. OFF, the
   * default. */
  ct_auto_init auto_init;

  /* Threads for the targets' filter steps, the caller's included; 0 takes
   * the machine's online cores. The tracks do not depend on it: each target
   * draws from its own random stream (ct-tracker.h). 0..64; 0. */
  int n_threads;

  ct_klt_params klt;
} ct_params;

/* Fills p with the defaults documented above. Params are plain values: the
 * tracker copies them at creation, and these calls are thread-safe. */
void ct_params_init (ct_params *p);

/* Checks every field, the KLT ones included; names the first bad one. */
ct_status ct_params_validate (const ct_params *p, ct_error *err);

/* The range of a field, as ct_params_validate checks it: the one place the
 * ranges are kept, so that bindings (the GStreamer element's property
 * specs) offer exactly what the library takes. */
typedef enum {
  CT_PARAM_INT,   /* int, or an enum stored as int */
  CT_PARAM_DOUBLE
} ct_param_type;

typedef struct {
  const char *name;    /* the field's C name, e.g. "sigma", "klt.max_features" */
  size_t offset;       /* of the field within ct_params */
  ct_param_type type;
  double min, max;     /* inclusive */
} ct_param_range;

/* Every checked field's range, in a static table of *n entries (the KLT
 * fields besides max_features keep their checks in ct_klt_params_validate). */
const ct_param_range *ct_params_ranges (int *n);

/* The range of the field called name, or NULL. */
const ct_param_range *ct_params_find_range (const char *name);

/* Reads or writes the field r describes, as a double. */
double ct_params_get (const ct_params *p, const ct_param_range *r);
void ct_params_set (ct_params *p, const ct_param_range *r, double value);

#ifdef __cplusplus
}
#endif
#endif
