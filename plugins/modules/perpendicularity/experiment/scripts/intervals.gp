# One metric of several variants over seeds: mean with its 95 % confidence interval (error bars)
# and each seed's value (grey circles, spread a little sideways so equal values stay visible).
# Files: data (columns 1 index, 2 mean, 3 ci low, 4 ci high, 5 variant name) and points (1 x, 2
# value). Variables: data, points, ylab, run_title, n, ci_label, bmargin (room for the names),
# ylo and yhi (the y range: the data's, never below 0 for a metric that cannot be negative).
if (!exists("scripts")) scripts = '.'
if (!exists("ylab")) ylab = 'value'
if (!exists("run_title")) run_title = ''
if (!exists("n")) n = 1
if (!exists("ci_label")) ci_label = 'mean, 95 % CI'
if (!exists("bmargin")) bmargin = 10
load scripts.'/common.gp'
set title run_title font title_font noenhanced
set ylabel ylab noenhanced
set xrange [0.5:n + 0.5]
unset autoscale x
set xtics rotate by 90 right noenhanced
set bmargin bmargin
if (exists("ylo") && exists("yhi")) set yrange [ylo:yhi]; set offsets graph 0, 0, 0, 0
plot points using 1:2 with points pt 6 ps 1.2 lc rgb '#888888' title 'each seed', \
     data using 1:2:3:4:xtic(5) with yerrorbars pt 7 ps 1.5 lw 2 lc rgb '#1f4fd6' title ci_label noenhanced
