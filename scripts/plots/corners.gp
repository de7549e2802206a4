# Corners before and after rounding (docs/autopilot.md "Corners"): the truth's horizontal
# distance from the waypoint polyline along the path, and the track at the 35 deg corner.
# gnuplot -e "a='dirA'; b='dirB'; la='label A'; lb='label B'; out='prefix'" corners.gp
set datafile separator ','
set terminal pngcairo size 1200,500 font ',10'
set grid
A = a.'/log.csv'; B = b.'/log.csv'
# Columns: x 2, y 3, truth_e_y 47, truth_progress 49, complete 45.
set output out.'_distance.png'
set title 'waypoints-3d, 0.3 m/s current: distance of the vehicle from the waypoint polyline'
set xlabel 'progress along the polyline [m]'; set ylabel '|truth cross-track| [m]'
set arrow from 150,graph 0 to 150,graph 1 nohead dt 3 lc rgb '#888888'
set arrow from 300,graph 0 to 300,graph 1 nohead dt 3 lc rgb '#888888'
set arrow from 450,graph 0 to 450,graph 1 nohead dt 3 lc rgb '#888888'
set arrow from 600,graph 0 to 600,graph 1 nohead dt 3 lc rgb '#888888'
set arrow from 750,graph 0 to 750,graph 1 nohead dt 3 lc rgb '#888888'
plot A using 49:($45 == 0 ? abs($47) : 1/0) every ::1 with lines lw 2 title la, \
     B using 49:($45 == 0 ? abs($47) : 1/0) every ::1 with lines lw 2 title lb
unset arrow
set terminal pngcairo size 800,700 font ',10'
set output out.'_corner35.png'
set title 'the 35 deg corner (waypoint at 442.6, -12.8 m; slope from -7 to 0 deg)'
set xlabel 'east y [m]'; set ylabel 'north x [m]'
set size ratio -1
set xrange [-25:5]; set yrange [420:470]
plot '-' using 2:1 with linespoints lw 3 lc rgb '#aaaaaa' title 'waypoints', \
     A using 3:2 every ::1 with lines lw 2 title la, B using 3:2 every ::1 with lines lw 2 title lb
297.721,26.047
442.61,-12.776
583.564,38.527
e
