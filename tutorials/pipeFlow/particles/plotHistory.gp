# cos(x1) of the four fibres against time: OpenFOAM (points) next to the
# analytic-Poiseuille scene of the C core (lines). Called by Allrun with
#   gnuplot -e "dir='particleRun/hist'; res='coarse'" particles/plotHistory.gp
set datafile separator ","
set terminal pngcairo size 1200,800 font ",11"
set output "images/fibreOrientation_".res.".png"
set multiplot layout 4,1 title "pipeFlow (".res." mesh): cos(x1) of the long axis, OpenFOAM (points) and analytic Poiseuille (line)"
set xrange [0:2.1]
set yrange [-1.05:1.05]
set ytics 1
set grid
types = "mhat0 mhat0025 mhat005 mhat01"
labels = "'mhat 0' 'mhat 0.025' 'mhat 0.05' 'mhat 0.1'"
do for [i=1:4] {
    t = word(types, i)
    if (i == 4) { set xlabel "t [s]" } else { unset xlabel }
    set ylabel word(labels, i)
    plot dir."/scene_".t.".csv" using 1:20 every ::1 with lines lw 1.5 lc rgb "#1f77b4" notitle, \
         dir."/foam_".t.".csv" using 1:5 every ::1 with points pt 7 ps 0.4 lc rgb "#d62728" notitle
}
unset multiplot
