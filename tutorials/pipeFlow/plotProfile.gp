# pipeFlow: u1 across the x2 diameter vs Poiseuille, and the error.
# gnuplot -e "res='coarse'" plotProfile.gp  ->  images/profile_<res>.png
# Optional: -e "cmp='DIR'" adds a second run's profiles directory (e.g. the
# other resolution) as a second curve, labelled by cmplabel.
if (!exists("res")) res = 'coarse'
t = system("ls -1 postProcessing/profiles | sort -g | tail -n 1")
f = sprintf("postProcessing/profiles/%s/x2Centre_U.xy", t)
U = 0.485; R = 2.1e-3
pois(x) = 2*U*(1 - x*x/(R*R))
set terminal pngcairo size 900,420 font ",10"
set output sprintf("images/profile_%s.png", res)
set multiplot layout 1,2
set xlabel "x_2 [mm]"; set ylabel "u_1 [m/s]"; set grid; set key bottom center
plot f u ($1*1e3):2 w l lw 2 t sprintf("simpleFoam (%s)", res), \
     pois(x*1e-3) w l dt 2 lw 2 lc rgb "black" t "Poiseuille 2U(1-r^2/R^2)"
set ylabel "(u_1 - u_{Poiseuille}) / (2U) [%]"; set key top center
plot f u ($1*1e3):(100*($2 - pois($1))/(2*U)) w l lw 2 t res, \
     (exists("cmp") ? cmp."/x2Centre_U.xy" : f) u ($1*1e3):(exists("cmp") ? 100*($2 - pois($1))/(2*U) : NaN) w l lw 2 t (exists("cmplabel") ? cmplabel : "")
unset multiplot
