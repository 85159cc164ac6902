# airwayBifurcation: velocity magnitude in the bifurcation plane x3 = 0 and
# the axial-velocity profiles across daughter 1 at s = 2 D.
# gnuplot plotFlow.gp -> images/flow_<mesh>.png  (after ./flowSummary)
mesh = system("cat constant/meshName 2>/dev/null || echo case")
t = system("ls -1 postProcessing/plane | sort -g | tail -n 1")
f = sprintf("postProcessing/plane/%s/x3Zero_U.xy", t)
# the array set leaves out points outside the mesh: put the rest back on
# the full grid (NaN outside), so that gnuplot can draw it as an image
grid = sprintf("< awk '{ n++; X[n] = $1; Y[n] = $2; M[n] = sqrt($4*$4 + $5*$5 + $6*$6) } \
  n > 1 && Y[n] == Y[n-1] && (dx == \"\" || X[n] - X[n-1] < dx) { dx = X[n] - X[n-1] } \
  n > 1 && Y[n] > Y[n-1] && (dy == \"\" || Y[n] - Y[n-1] < dy) { dy = Y[n] - Y[n-1] } \
  END { x0 = X[1]; y0 = Y[1]; for (k = 1; k <= n; k++) if (X[k] < x0) x0 = X[k]; \
        for (k = 1; k <= n; k++) { i = int((X[k] - x0) / dx + 0.5); j = int((Y[k] - y0) / dy + 0.5); V[i, j] = M[k]; if (i > ni) ni = i; if (j > nj) nj = j } \
        for (j = 0; j <= nj; j++) { for (i = 0; i <= ni; i++) printf \"%%g %%g %%s\\n\", 1e3 * (x0 + i * dx), 1e3 * (y0 + j * dy), ((i, j) in V) ? V[i, j] : \"NaN\"; print \"\" } }' %s", f)

set terminal pngcairo size 1100,900 font ",11"
set output sprintf("images/flow_%s.png", mesh)
set multiplot layout 2,1 title sprintf("airwayBifurcation: Re = 500, u_{in} = 1.263 m/s, mesh %s (%s cells)", mesh, system("sed -n 's/^cells //p' postProcessing/flowSummary.dat"))
set size ratio -1
set xlabel "x_1 [mm]"; set ylabel "x_2 [mm]"
set cblabel "|U| [m/s]"
set palette defined (0 "#000090", 1 "#000fff", 2 "#0090ff", 3 "#0fffee", 4 "#90ff70", 5 "#ffee00", 6 "#ff7000", 7 "#ee0000", 8 "#7f0000")
set cbrange [0:*]
# the profile lines (geometry of sampleDict: s = 2 D on daughter 1)
th = 30*pi/180; s = 12; R = 3
set arrow 1 from s*cos(th) + R*sin(th), s*sin(th) - R*cos(th) to s*cos(th) - R*sin(th), s*sin(th) + R*cos(th) nohead lw 2 lc rgb "white" front
set xrange [-32:24]; set yrange [-15:15]
plot grid u 1:2:3 w image notitle
set autoscale xy
unset arrow 1
set size noratio
set size 1, 0.5
set xlabel "distance across daughter 1 at s = 2 D [mm] (inPlane: from the inner, carina-side wall; outPlane: from x_3 = -R)"
set ylabel "u along the daughter axis [m/s]"
set grid; set key top right
plot "postProcessing/profileInPlane.dat" u ($1*1e3):2 w l lw 2 t "inPlane (x_1-x_2 plane)", \
     "postProcessing/profileOutPlane.dat" u ($1*1e3):2 w l lw 2 t "outPlane (along x_3)", 0 w l lc rgb "gray" notitle
unset multiplot
