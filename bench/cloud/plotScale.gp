# bench/cloud: the scale stage (scale.csv of scale.py): CPU per parcel-step in flight and
# peak RSS against the parcels released at once, one curve per cloud.
#   gnuplot -e "dir='results'" plotScale.gp
if (!exists("dir")) dir = 'results'
set datafile separator ','
set terminal pngcairo size 1200,480 font 'sans,10'
set output dir.'/scale.png'
set multiplot layout 1,2 title 'airwayBifurcation frozen flow: parcels released at once, flow steps of the window (CPU under load)'
set logscale x
set grid
set key top right font ',9'
set xlabel 'parcels'
# columns: 1 cloud, 2 integration, 3 parcels, 4 us/parcel-step, 5 peak RSS [bytes]
is(s) = (strcol(1) eq s)
clouds = "ipe_spheres ipe_fibres ipe_fibres_+_inclusion OpenFOAM_kinematicCloud"
name(i) = system(sprintf("echo '%s' | tr _ ' '", word(clouds, i)))
set ylabel 'CPU per parcel-step in flight [us]'
set yrange [0:*]
plot for [i=1:4] dir.'/scale.csv' every ::1 using (is(name(i)) ? $3 : NaN):4 \
    with linespoints pt 7 lw 2 title name(i)
set ylabel 'peak RSS [MB]'
set yrange [0:*]
plot for [i=1:4] dir.'/scale.csv' every ::1 using (is(name(i)) ? $3 : NaN):($5/2**20) \
    with linespoints pt 7 lw 2 title name(i)
unset multiplot
