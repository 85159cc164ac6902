# Deposition efficiency against Stokes number: fibres with and without
# inclusions, spheres, the sphere correlations and Kim & Fisher's data.
#   gnuplot -e "dir='particleRun/results'; mode='quick'" particles/plotDE.gp
set datafile separator ","
set terminal pngcairo size 1000,700 font ",12"
set output "images/DE_".mode.".png"
set title "60 deg bifurcation, Re 500 (".mode." mode): deposition efficiency"
set xlabel "Stk = rho_p d_{eq}^2 u_{in} / (18 mu D)"
set ylabel "DE = deposited / injected"
set logscale x
set xrange [0.008:0.6]
set yrange [0:1]
set key top left
set grid
$kimFisher << EOD
0.05,0.063
0.14,0.375
0.27,0.684
EOD
plot dir."/correlations.csv" using 1:2 with lines dt 2 lc rgb "#7f7f7f" title "Yeh-Schum, theta 30 deg", \
     dir."/correlations.csv" using 1:3 with lines dt 3 lc rgb "#7f7f7f" title "Yeh-Schum, theta 60 deg", \
     dir."/correlations.csv" using 1:4 with lines dt 4 lc rgb "#8c564b" title "Zhang et al. (capped at 1), theta 30 deg", \
     dir."/correlations.csv" using 1:5 with lines dt 5 lc rgb "#8c564b" title "Zhang et al. (capped at 1), theta 60 deg", \
     $kimFisher using 1:2 with points pt 5 ps 1.5 lc rgb "black" title "Kim and Fisher (spheres)", \
     dir."/DE_spheres.csv" using 1:2 with linespoints pt 6 ps 1.3 lw 2 lc rgb "#2ca02c" title "spheres (ipe)", \
     dir."/DE_fibres_mhat0.csv" using 1:2 with linespoints pt 7 lw 2 lc rgb "#1f77b4" title "fibres lambda 20, homogeneous", \
     dir."/DE_fibres_mhat0p025.csv" using 1:2 with linespoints pt 9 lw 2 lc rgb "#ff7f0e" title "fibres, mhat 0.025", \
     dir."/DE_fibres_mhat0p05.csv" using 1:2 with linespoints pt 11 lw 2 lc rgb "#d62728" title "fibres, mhat 0.05"
