/* The extent of a moving object (ct-moving.c): the pixels around a group
 * of moving features that changed unlike the camera, for the
 * detector-free start, whose groups of features hold only the parts of an
 * object that move rigidly (a walker's upper body). */
#ifndef CT_MOVING_H
#define CT_MOVING_H

#include "ct-private.h"

typedef struct {
  /* The last two frames kept, older then mid: the object is found on mid,
   * where it changed from older and to the current frame. */
  uint8_t *older, *mid;
  int width, height, n_kept;
  ct_pt cam_mid;          /* the camera's motion from older to mid */
  /* Per pair (older and mid, mid and the current frame), the difference
   * above which a pixel changed: 3 robust sigmas of the pair's
   * differences; -1 where not measured. */
  float noise_old, noise_new;
  int *hist;              /* 256 bins: a pair's differences */
  /* The cells of the window being grown: their moving pixels' bounds,
   * and the flood fill's marks and stack. */
  int cols, rows, capacity;
  int *lo_x, *lo_y, *hi_x, *hi_y, *stack;
  uint8_t *seen;
  void *cell_block;       /* the one allocation the cells' arrays share */
} ct_moving;

/* Frees what m holds; m may be zeroed and never used. */
void ct_moving_release (ct_moving *m);

/* Forgets the frames kept. */
void ct_moving_reset (ct_moving *m);

/* Starts a search on cur, the camera having moved the image by cam since
 * the frame kept last, and measures that pair's noise. False while fewer
 * than two frames of cur's size are kept, or out of memory: the extents
 * are then not measured. */
bool ct_moving_begin (ct_moving *m, const ct_gray_view *cur, ct_pt cam);

/* The object of seed, a group's box in cur that moved by motion since the
 * frame kept last: the box, back where it was in that frame, grown over
 * the pixels there that changed both from the frame before and to cur, by
 * more than the pair's noise plus what `tolerance` px of motion explain on
 * their gradient, cells of `link` px joining when they touch, within the
 * box grown by its own size on each side; then brought to cur. Returns
 * seed joined to that, or seed when nothing there changed. */
ct_box ct_moving_extent (ct_moving *m, const ct_gray_view *cur, ct_pt cam,
    ct_box seed, ct_pt motion, float tolerance, float link);

/* Keeps cur, the camera having moved the image by cam since the frame kept
 * last; false out of memory (the frames kept are then forgotten). */
bool ct_moving_keep (ct_moving *m, const ct_gray_view *cur, ct_pt cam);

#endif
