# Fig. 11 equivalent: plane minus module orientation per axis, with the tolerance bands.
# Data columns: 1 time_s, 2 rx difference in BASE, 3 ry difference in BASE,
#               4 rx error in the module frame, 5 ry error in the module frame (deg).
# Variables: data, out, fmt, scripts, tol_rx, tol_ry, has_diff, has_error, rx_label, ry_label,
#            run_title.
if (!exists("scripts")) scripts = '.'
if (!exists("data")) data = 'fig11.dat'
if (!exists("tol_rx")) tol_rx = 0.5
if (!exists("tol_ry")) tol_ry = 1.5
if (!exists("has_diff")) has_diff = 1
if (!exists("has_error")) has_error = 0
if (!exists("rx_label")) rx_label = 'C'
if (!exists("ry_label")) ry_label = 'B'
if (!exists("run_title")) run_title = ''
load scripts.'/common.gp'
set multiplot layout 2,1 title 'Plane minus module orientation '.run_title font title_font
set xlabel 'time (s)'
do for [axis = 1:2] {
  tol = (axis == 1 ? tol_rx : tol_ry)
  diff = 1 + axis
  err = 3 + axis
  label = (axis == 1 ? rx_label : ry_label)
  set ylabel (axis == 1 ? 'θ_{Rx} error (°)' : 'θ_{Ry} error (°)')
  band = sprintf('tolerance ±%g°', tol)
  if (has_diff && has_error) {
    plot data using 1:diff with lines ls 5 title 'Δ'.label.' in BASE', \
         '' using 1:err with lines ls 2 lw 1.0 title 'module frame', \
         tol with lines ls 6 title band, -tol with lines ls 6 notitle
  } else {
    if (has_diff) {
      plot data using 1:diff with lines ls 5 title 'Δ'.label.' in BASE', \
           tol with lines ls 6 title band, -tol with lines ls 6 notitle
    }
    if (has_error) {
      plot data using 1:err with lines ls 2 title 'module frame', \
           tol with lines ls 6 title band, -tol with lines ls 6 notitle
    }
  }
}
unset multiplot
