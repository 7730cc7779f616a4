# Shared look of mint's figures: white background, serif-free paper style, light grid.
# Variables (set with gnuplot -e): fmt = 'png' | 'svg', out = output file.
if (!exists("fmt")) fmt = 'png'
if (!exists("out")) out = 'figure.'.fmt
set encoding utf8
if (fmt eq 'svg') {
  title_font = 'Helvetica,16'
  set terminal svg size 1000,700 dynamic enhanced font 'Helvetica,13' linewidth 1.2 background rgb 'white'
} else {
  title_font = 'Helvetica,21'
  set terminal pngcairo size 1500,1050 enhanced font 'Helvetica,17' linewidth 1.6 background rgb 'white'
}
set output out
set border 3 lw 1
set tics nomirror out
set grid xtics ytics lc rgb '#d9d9d9' lw 1 dt 1
# legend above each panel, in one row, so it never hides data
set key outside top center horizontal nobox samplen 2.5 width 2
set autoscale xfix
set offsets graph 0, 0, 0.08, 0.08
set datafile missing 'NaN'
set style line 1 lc rgb '#000000' lw 1.0   # raw
set style line 2 lc rgb '#1f4fd6' lw 1.6   # filtered
set style line 3 lc rgb '#c0392b' lw 1.6   # A
set style line 4 lc rgb '#1f4fd6' lw 1.6   # B
set style line 5 lc rgb '#000000' lw 1.6   # C
set style line 6 lc rgb '#008000' lw 1.8 dt 3   # tolerance band (green dotted, as in the paper)
