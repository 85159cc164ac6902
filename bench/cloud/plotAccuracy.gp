# bench/cloud: accuracy against cost of the quick bifurcation study (accuracy.csv of
# bench.py): the largest error over the particle types of the deposition efficiency and of
# the mean deposition position, against CPU time; etd2 at five tolerances (labelled), the
# decoupled and inertia-free models, model auto and maxCo 0.6 and 1, all at rtol 1e-2.
#   gnuplot -e "dir='results'" plotAccuracy.gp
if (!exists("dir")) dir = 'results'
set datafile separator ','
set terminal pngcairo size 1200,480 font 'sans,10'
set output dir.'/accuracy.png'
set multiplot layout 1,2 title 'airwayBifurcation quick study: error against the etd2 rtol 1e-4 reference, against CPU time (serial)'
set logscale y
set grid
set key top right font ',9'
set xlabel 'CPU time of the time loop [s]'
set offsets graph 0.05, graph 0.1, graph 0.1, graph 0.1
# columns: 1 run, 2 CPU, 3 sub-steps, 4 max |dDE|, 5 max |dx_mean|/D. The reference (first
# data row) has no error; an error of zero is drawn at the floor 1e-4.
lo(x) = (x > 1e-4 ? x : 1e-4)
is(s) = (strstrt(strcol(1), s) > 0)
rt(s) = substr(s, strstrt(s, "rtol") + 5, strlen(s))
do for [c in "4 5"] {
    col = c + 0
    set ylabel (col == 4 ? 'max over types |DE - DE_{ref}|' : 'max over types |mean contact point - ref| / D')
    plot dir.'/accuracy.csv' every ::2 using (is("etd2") ? $2 : NaN):(lo(column(col))) \
            with linespoints pt 7 ps 1.2 lc rgb '#1f77b4' title 'coupled, etd2, rtol as labelled', \
         '' every ::2 using (is("etd2") ? $2 : NaN):(lo(column(col))):(rt(strcol(1))) \
            with labels left offset 0.8,0.5 font ',8' notitle, \
         '' every ::2 using (is("decoupled") ? $2 : NaN):(lo(column(col))) \
            with points pt 5 ps 1.4 lc rgb '#2ca02c' title 'decoupled (no C-G coupling)', \
         '' every ::2 using (is("inertiaFree rtol") ? $2 : NaN):(lo(column(col))) \
            with points pt 9 ps 1.6 lc rgb '#d62728' title 'inertia-free (heun2)', \
         '' every ::2 using (is("inertiaFree dopri5") ? $2 : NaN):(lo(column(col))) \
            with points pt 8 ps 1.6 lc rgb '#d62728' title 'inertia-free (dopri5)', \
         '' every ::2 using (is("auto rtol") ? $2 : NaN):(lo(column(col))) \
            with points pt 6 ps 2.0 lw 2 lc rgb '#ff7f0e' title 'model auto (tolerance 0.01)', \
         '' every ::2 using (is("auto tolerance") ? $2 : NaN):(lo(column(col))) \
            with points pt 4 ps 1.8 lw 2 lc rgb '#8c564b' title 'model auto, tolerance 1', \
         '' every ::2 using (is("maxCo") ? $2 : NaN):(lo(column(col))) \
            with linespoints pt 13 ps 1.4 lc rgb '#9467bd' title 'maxCo 0.6, 1 (rtol 1e-2; others 0.3)', \
         '' every ::2 using (is("maxCo") ? $2 : NaN):(lo(column(col))):(substr(strcol(1), 1, strstrt(strcol(1), " rtol") - 1)) \
            with labels left offset 0.8,-0.6 font ',8' textcolor rgb '#9467bd' notitle
}
unset multiplot
