cornertrack_eval = executable('cornertrack-eval',
  'cornertrack-eval.c', 'ct-eval-init.c',
  include_directories : ct_inc,
  dependencies : [gst_dep, gstvideo_dep, libm],
  install : true)
