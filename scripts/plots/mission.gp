# Plots of one mission run (auv-sim mission): the paper's Figures 6-9 and the actuators.
# gnuplot -e "dir='out/run'; name='title'" scripts/plots/mission.gp
set datafile separator ','
set terminal pngcairo size 1200,800 font ',10'
log = dir.'/log.csv'
set key autotitle columnhead
set grid

set output dir.'/path_3d.png'
set title name.': path and track (Fig. 6)'
set xlabel 'north x [m]'; set ylabel 'east y [m]'; set zlabel 'depth z [m]' rotate
set view 60, 30
set zrange [*:*] reverse
splot dir.'/path.csv' using 1:2:3 with lines lw 2 lc rgb '#888888' title 'path', \
      log using 2:3:4 with lines lw 2 lc rgb '#1f77b4' title 'track'
set zrange [*:*] noreverse

set output dir.'/cross_track.png'
set title name.': horizontal position (cross-track) error (Fig. 7)'
set xlabel 't [s]'; set ylabel 'e_y [m] (> 0: starboard of the path)'
plot log using 1:47 with lines lw 2 title 'e_y (truth)', '' using 1:22 with lines lw 1 dt 2 title 'e_y (node belief)'

set output dir.'/depth_error.png'
set title name.': depth error (Fig. 8)'
set ylabel 'e_z = z - z_d [m]'
plot log using 1:48 with lines lw 2 title 'e_z (truth)', '' using 1:23 with lines lw 1 dt 2 title 'e_z (node belief)'

set output dir.'/speed_error.png'
set title name.': surge speed error (Fig. 9)'
set ylabel 'e_u = u - u_d [m/s]'
plot log using 1:24 with lines lw 2 title 'e_u'

set output dir.'/actuators.png'
set multiplot layout 2,1 title name.': actuators'
unset title
set ylabel 'fins [deg]'
plot log using 1:($31*180/pi) with lines lw 2 title 'rudder', '' using 1:($32*180/pi) with lines lw 2 title 'stern plane', \
     '' using 1:($29*180/pi) with lines dt 2 title 'rudder cmd', '' using 1:($30*180/pi) with lines dt 2 title 'stern cmd'
set ylabel 'propellers [rpm]'
plot log using 1:33 with lines lw 2 title 'port', '' using 1:34 with lines lw 2 title 'starboard'
unset multiplot
