# Local deposition fractions along x1 and x2, homogeneous against mhat 0.05
# fibres, at Stk 0.1, 0.2, 0.5 (the paper's Fig. 22), and where they land.
#   gnuplot -e "dir='particleRun/results'; mode='quick'" particles/plotMaps.gp
set datafile separator ","
set terminal pngcairo size 1400,900 font ",11"
set output "images/depositionMaps_".mode.".png"
set multiplot layout 2,3 title "Deposition fraction per bin (".mode." mode): homogeneous (blue) vs mhat 0.05 (red) fibres"
set grid
set style fill transparent solid 0.4
stks = "0p1 0p2 0p5"
labels = "0.1 0.2 0.5"
do for [i=1:3] {
    s = word(stks, i)
    set title "Stk ".word(labels, i).": along x1"
    set xlabel "x1 [m]"
    plot dir."/maps_fibre_Stk".s."_mhat0.csv" using 2:3 with boxes lc rgb "#1f77b4" title "mhat 0", \
         dir."/maps_fibre_Stk".s."_mhat0p05.csv" using 2:3 with boxes lc rgb "#d62728" title "mhat 0.05"
}
do for [i=1:3] {
    s = word(stks, i)
    set title "Stk ".word(labels, i).": along x2"
    set xlabel "x2 [m]"
    plot dir."/maps_fibre_Stk".s."_mhat0.csv" using 4:5 with boxes lc rgb "#1f77b4" title "mhat 0", \
         dir."/maps_fibre_Stk".s."_mhat0p05.csv" using 4:5 with boxes lc rgb "#d62728" title "mhat 0.05"
}
unset multiplot

set output "images/depositionWall_".mode.".png"
set terminal pngcairo size 1200,700 font ",11"
set multiplot layout 1,2 title "Where the fibres land (contact points projected on x1-x2)"
set size ratio -1
unset grid
set xlabel "x1 [m]"
set ylabel "x2 [m]"
do for [i=2:3] {
    s = word(stks, i)
    set title "Stk ".word(labels, i)
    plot dir."/wall_fibre_Stk".s."_mhat0.csv" using 1:2 every ::1 with points pt 7 ps 0.4 lc rgb "#1f77b4" title "mhat 0", \
         dir."/wall_fibre_Stk".s."_mhat0p05.csv" using 1:2 every ::1 with points pt 7 ps 0.4 lc rgb "#d62728" title "mhat 0.05"
}
unset multiplot
