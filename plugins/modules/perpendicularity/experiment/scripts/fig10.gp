# Fig. 10 equivalent: (a) orientation of the target plane, (b) of the module, both in BASE.
# Data columns: 1 time_s, 2-4 plane A B C, 5-7 module A B C (deg).
# Variables: data, out, fmt, scripts, has_plane, has_module, run_title.
if (!exists("scripts")) scripts = '.'
if (!exists("data")) data = 'fig10.dat'
if (!exists("has_plane")) has_plane = 1
if (!exists("has_module")) has_module = 1
if (!exists("run_title")) run_title = ''
load scripts.'/common.gp'
rows = has_plane + has_module
set multiplot layout rows,1 title 'Orientation in BASE '.run_title font title_font
set xlabel 'time (s)'
set ylabel 'angle (°)'
if (has_plane) {
  set title '(a) target plane' offset 0,-0.3
  plot data using 1:2 with lines ls 3 title 'A', '' using 1:3 with lines ls 4 title 'B', '' using 1:4 with lines ls 5 title 'C'
}
if (has_module) {
  set title '(b) perpendicularity module' offset 0,-0.3
  plot data using 1:5 with lines ls 3 title 'A', '' using 1:6 with lines ls 4 title 'B', '' using 1:7 with lines ls 5 title 'C'
}
unset multiplot
