# Fig. 9 equivalent: angular deviation of the plane in the module frame, raw and filtered.
# Data columns: 1 time_s, 2 rx raw, 3 rx filtered, 4 ry raw, 5 ry filtered (deg).
# Variables: data, out, fmt, scripts (directory of common.gp), has_raw, has_filtered, run_title.
if (!exists("scripts")) scripts = '.'
if (!exists("data")) data = 'fig9.dat'
if (!exists("has_raw")) has_raw = 1
if (!exists("has_filtered")) has_filtered = 1
if (!exists("run_title")) run_title = ''
load scripts.'/common.gp'
set multiplot layout 2,1 title 'Angular deviation in the module frame '.run_title font title_font
set xlabel 'time (s)'
do for [axis = 1:2] {
  raw = 2 * axis
  filtered = raw + 1
  set ylabel (axis == 1 ? 'θ_{Rx} (°)' : 'θ_{Ry} (°)')
  if (has_raw && has_filtered) {
    plot data using 1:raw with lines ls 1 title 'raw', '' using 1:filtered with lines ls 2 title 'filtered'
  } else {
    if (has_raw) { plot data using 1:raw with lines ls 1 title 'raw' }
    if (has_filtered) { plot data using 1:filtered with lines ls 2 title 'filtered' }
  }
}
unset multiplot
