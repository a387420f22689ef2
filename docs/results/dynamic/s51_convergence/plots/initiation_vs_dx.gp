# crack initiation time against dx
# Redraw with: gnuplot initiation_vs_dx.gp
if (strstrt(GPVAL_TERMINALS, 'pngcairo') > 0) {
  set terminal pngcairo size 960,640 noenhanced font 'Sans,11'
} else {
  set terminal png size 960,640 noenhanced
}
if (!exists('output_file')) output_file = 'initiation_vs_dx.png'
set output output_file
set title 'crack initiation time against dx'
set xlabel 'lattice.spacing'
set ylabel 'crack.initiation_time'
set grid
set key below
set format y '%g'
set format x '%g'
set logscale x
set offsets 0, 0, graph 0.05, graph 0.05
plot 'initiation_vs_dx.dat' index 0 using 1:2 with points pt 7 ps 1.1 title 'body.cutout.notch.shape = square', \
     'initiation_vs_dx.dat' index 1 using 1:2 with points pt 7 ps 1.1 title 'body.cutout.notch.shape = semicircle'
unset output
