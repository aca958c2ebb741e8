project('cornertrack', 'c',
  version : '0.1.0',
  license : 'LGPL-2.1-or-later',
  meson_version : '>= 1.0.0',
  default_options : [
    'warning_level=2',
    'c_std=c11',
    'cpp_std=c++17',
    'buildtype=debugoptimized',
  ])

cc = meson.get_compiler('c')
add_project_arguments(cc.get_supported_arguments(['-Wshadow', '-Wstrict-prototypes',
    '-Wmissing-prototypes', '-Wno-unused-parameter']), language : 'c')
add_project_arguments('-D_GNU_SOURCE', language : 'c')

# With UBSan, also the float-to-int casts it leaves out by default: a box
# far outside the frame once overflowed one.
if get_option('b_sanitize').contains('undefined')
  add_project_arguments('-fsanitize=float-cast-overflow', language : ['c', 'cpp'])
  add_project_link_arguments('-fsanitize=float-cast-overflow', language : ['c', 'cpp'])
endif

libm = cc.find_library('m', required : false)
glib_dep = dependency('glib-2.0', version : '>= 2.74')
gst_req = '>= 1.22'

cdata = configuration_data()
cdata.set_quoted('PACKAGE', meson.project_name())
cdata.set_quoted('PACKAGE_VERSION', meson.project_version())
configure_file(output : 'config.h', configuration : cdata)
config_inc = include_directories('.')

subdir('lib')

gst_dep = dependency('gstreamer-1.0', version : gst_req, required : get_option('plugin'))
gstbase_dep = dependency('gstreamer-base-1.0', version : gst_req, required : get_option('plugin'))
gstvideo_dep = dependency('gstreamer-video-1.0', version : gst_req, required : get_option('plugin'))
build_plugin = gst_dep.found() and gstbase_dep.found() and gstvideo_dep.found()
if build_plugin
  subdir('plugin')
  subdir('tools')
endif

check_dep = dependency('check', required : get_option('tests'))
if check_dep.found()
  subdir('tests')
endif

if get_option('examples').allowed() and build_plugin
  subdir('examples')
endif

# GStreamer's plugin scanner is another process without the sanitizer
# runtime: under asan the tests load plugins themselves.
add_test_setup('asan',
  env : ['ASAN_OPTIONS=detect_leaks=1:abort_on_error=1:fast_unwind_on_malloc=0',
    'LSAN_OPTIONS=suppressions=' + meson.project_source_root() / 'tests' / 'lsan.supp',
    'GST_REGISTRY_FORK=no',
    'UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1',
    'CK_FORK=no', 'CK_DEFAULT_TIMEOUT=600'],
  timeout_multiplier : 4)
add_test_setup('valgrind',
  exe_wrapper : ['valgrind', '--error-exitcode=1', '--leak-check=full',
    '--errors-for-leak-kinds=definite', '--num-callers=30',
    '--suppressions=' + meson.project_source_root() / 'tests' / 'valgrind.supp'],
  env : ['CK_FORK=no', 'CK_DEFAULT_TIMEOUT=1200', 'G_SLICE=always-malloc'],
  timeout_multiplier : 20)
