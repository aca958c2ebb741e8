plugins_install_dir = get_option('libdir') / 'gstreamer-1.0'
plugin_build_dir = meson.current_build_dir()

gstcornertrack = shared_module('gstcornertrack',
  'plugin.c',
  'gstcornertrack.c',
  'gstcornertrackboxes.c',
  'gstcornertrackdetect.c',
  'gstcornertrackformats.c',
  'gstcornertrackmeta.c',
  'gstcornertrackoverlay.c',
  # GST_PLUGIN_DEFINE leaves its reserved fields to zero-initialisation.
  c_args : ['-DHAVE_CONFIG_H', '-Wno-missing-field-initializers'],
  include_directories : config_inc,
  dependencies : [cornertrack_dep, gst_dep, gstbase_dep, gstvideo_dep, libm],
  gnu_symbol_visibility : 'hidden',
  install : true,
  install_dir : plugins_install_dir)


# `meson devenv -C build` finds the plugin in the build tree.
devenv = environment()
devenv.prepend('GST_PLUGIN_PATH', plugin_build_dir)
meson.add_devenv(devenv)

# Every test that loads the plugin: ours from the build tree, the system's
# for everything else, and a registry of the tests' own.
plugin_test_env = environment()
plugin_test_env.set('GST_PLUGIN_PATH_1_0', plugin_build_dir)
plugin_test_env.set('GST_PLUGIN_SYSTEM_PATH_1_0', gst_dep.get_variable('pluginsdir'))
plugin_test_env.set('GST_REGISTRY_1_0', meson.project_build_root() / 'tests' / 'registry.dat')
