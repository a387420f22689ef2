# s41: PD wall time against dx (m = 6), adr and cg_static
# Redraw with: gnuplot wall_time_vs_dx.gp
if (strstrt(GPVAL_TERMINALS, 'pngcairo') > 0) {
  set terminal pngcairo size 960,640 noenhanced font 'Sans,11'
} else {
  set terminal png size 960,640 noenhanced
}
if (!exists('output_file')) output_file = 'wall_time_vs_dx.png'
set output output_file
set title 's41: PD wall time against dx (m = 6), adr and cg_static'
set xlabel 'lattice.spacing'
set ylabel 'wall_seconds'
set grid
set key below
set format y '%g'
set format x '%g'
set logscale x
set logscale y
set offsets 0, 0, 0, 0
plot 'wall_time_vs_dx.dat' index 0 using 1:2 with linespoints lw 1.5 pt 7 ps 1.1 title 'solver.type = adr', \
     'wall_time_vs_dx.dat' index 1 using 1:2 with linespoints lw 1.5 pt 7 ps 1.1 title 'solver.type = cg_static'
unset output
