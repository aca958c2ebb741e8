plugins_install_dir = get_option('libdir') / 'gstreamer-1.0'

gstcornertrack = shared_module('gstcornertrack',
  'plugin.c',
  'gstcornertrack.c',
  'gstcornertrackboxes.c',
  'gstcornertrackmeta.c',
  'gstcornertrackoverlay.c',
  # GST_PLUGIN_DEFINE leaves its reserved fields to zero-initialisation.
  c_args : ['-DHAVE_CONFIG_H', '-Wno-missing-field-initializers'],
  include_directories : config_inc,
  dependencies : [cornertrack_dep, gst_dep, gstbase_dep, gstvideo_dep, libm],
  gnu_symbol_visibility : 'hidden',
  install : true,
  install_dir : plugins_install_dir)

plugin_build_dir = meson.current_build_dir()
