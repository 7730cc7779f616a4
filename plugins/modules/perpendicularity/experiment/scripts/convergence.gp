# A search's convergence (mint tune): file data, columns 1 evaluation, 2 objective value,
# 3 feasible (1/0), 4 best so far (feasible first, then lower). Variables: data, run_title, logy.
if (!exists("scripts")) scripts = '.'
if (!exists("run_title")) run_title = ''
if (!exists("logy")) logy = 0
load scripts.'/common.gp'
set title run_title font title_font noenhanced
set xlabel 'evaluation'
set ylabel 'objective (penalty + goal; lower is better)'
if (logy) set logscale y; set offsets graph 0, graph 0, graph 0.08, graph 0.08
plot data using 1:($3 == 0 ? $2 : NaN) with points pt 2 ps 0.9 lc rgb '#999999' title 'constraints not met', \
     data using 1:($3 == 1 ? $2 : NaN) with points pt 7 ps 0.9 lc rgb '#1f4fd6' title 'constraints met', \
     data using 1:4 with steps lw 2 lc rgb '#d62728' title 'best so far'
