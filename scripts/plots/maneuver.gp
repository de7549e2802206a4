# Plots of one open-loop manoeuvre CSV (auv-sim maneuver).
# gnuplot -e "in='run.csv'; out='run.png'; name='title'" scripts/plots/maneuver.gp
set datafile separator ','
set terminal pngcairo size 1400,900 font ',10'
set output out
set multiplot layout 2,2 title name
set key autotitle columnhead
set grid
set title 'Track (north up)'
set xlabel 'east y [m]'; set ylabel 'north x [m]'
set size ratio -1
plot in using 9:8 with lines lw 2 title 'track'
set size noratio
set title 'Depth'
set xlabel 't [s]'; set ylabel 'z [m] (down)'
set yrange [*:*] reverse
plot in using 1:10 with lines lw 2 title 'z'
set yrange [*:*] noreverse
set title 'Speed and rates'
set ylabel 'u [m/s], r and q [deg/s]'
plot in using 1:2 with lines lw 2 title 'u', '' using 1:($7*180/pi) with lines title 'r', \
     '' using 1:($6*180/pi) with lines title 'q'
set title 'Attitude and fins'
set ylabel '[deg]'
plot in using 1:($13*180/pi) with lines lw 2 title 'psi', '' using 1:($12*180/pi) with lines title 'theta', \
     '' using 1:($14*180/pi) with lines title 'rudder', '' using 1:($15*180/pi) with lines title 'stern'
unset multiplot
