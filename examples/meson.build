track_file = executable('track-file', 'track-file.c',
  dependencies : [gst_dep, gstvideo_dep])

# The examples run on the demo clip as tests of the plugin layer.
if get_option('tests').allowed()
  demo_clip = meson.project_source_root() / 'data' / 'pets09-s2l1-first200.avi'
  test('example-c', track_file, args : [demo_clip, '498,157,31,75', '20'],
    env : plugin_test_env, suite : 'plugin', depends : gstcornertrack)
  # Debian's python3 carries GI; another one first on PATH may not. An
  # interpreter without the sanitizer runtime cannot load a sanitized plugin.
  gi_python = find_program('/usr/bin/python3', 'python3', required : false)
  if gi_python.found() and get_option('b_sanitize') == 'none'
    test('example-python', gi_python,
      args : [meson.current_source_dir() / 'track_file.py', demo_clip,
        '498,157,31,75', '20'],
      env : plugin_test_env, suite : 'plugin', depends : gstcornertrack)
  endif
endif
