cornertrack_eval = executable('cornertrack-eval',
  'cornertrack-eval.c', 'ct-eval-init.c',
  dependencies : [cornertrack_dep, gst_dep, gstvideo_dep, libm],
  install : true)
