# One channel of several runs: files prefix_1.dat ... prefix_n.dat, columns 1 time_s, 2 value.
# Variables: prefix, n, names (space-separated run names), ylab, out, fmt, scripts, run_title.
if (!exists("scripts")) scripts = '.'
if (!exists("prefix")) prefix = 'overlay'
if (!exists("n")) n = 1
if (!exists("names")) names = ''
if (!exists("ylab")) ylab = 'value'
if (!exists("run_title")) run_title = ''
load scripts.'/common.gp'
set title run_title font title_font
set xlabel 'time (s)'
set ylabel ylab
plot for [i = 1:n] sprintf('%s_%d.dat', prefix, i) using 1:2 with lines lw 1.5 title word(names, i) noenhanced
