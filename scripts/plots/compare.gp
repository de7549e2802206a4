# The paper's Figures 6-9 with two runs (without and with current) in each figure.
# gnuplot -e "a='dirA'; b='dirB'; la='label A'; lb='label B'; out='prefix'; name='title'" compare.gp
set datafile separator ','
# Cross-track and depth errors are the truth (log.csv truth_e_y, truth_e_z: columns 47, 48).
set terminal pngcairo size 1200,800 font ',10'
set key autotitle columnhead
set grid
A = a.'/log.csv'; B = b.'/log.csv'

set output out.'_fig6_path_3d.png'
set title name.': spatial path following (Fig. 6)'
set xlabel 'north x [m]'; set ylabel 'east y [m]'; set zlabel 'depth z [m]' rotate
set view 60, 30
set zrange [*:*] reverse
splot a.'/path.csv' using 1:2:3 with lines lw 3 lc rgb '#aaaaaa' title 'path', \
      A using 2:3:4 with lines lw 2 title la, B using 2:3:4 with lines lw 2 dt 2 title lb
set zrange [*:*] noreverse

set output out.'_fig7_cross_track.png'
set title name.': position error in the horizontal plane (Fig. 7)'
set xlabel 't [s]'; set ylabel 'cross-track e_y [m]'
plot A using 1:47 with lines lw 2 title la, B using 1:47 with lines lw 2 title lb

set output out.'_fig8_depth_error.png'
set title name.': depth error (Fig. 8)'
set ylabel 'e_z = z - z_d [m]'
plot A using 1:48 with lines lw 2 title la, B using 1:48 with lines lw 2 title lb

set output out.'_fig9_speed_error.png'
set title name.': surge speed error (Fig. 9)'
set ylabel 'e_u = u - u_d [m/s]'
plot A using 1:24 with lines lw 2 title la, B using 1:24 with lines lw 2 title lb

set output out.'_steady_zoom.png'
set multiplot layout 3,1 title name.': after convergence (t >= 120 s)'
unset title
set xrange [120:*]
set ylabel 'e_y [m]'
plot A using 1:47 with lines lw 2 title la, B using 1:47 with lines lw 2 title lb
set ylabel 'e_z [m]'
plot A using 1:48 with lines lw 2 title la, B using 1:48 with lines lw 2 title lb
set ylabel 'e_u [m/s]'
plot A using 1:24 with lines lw 2 title la, B using 1:24 with lines lw 2 title lb
unset multiplot
