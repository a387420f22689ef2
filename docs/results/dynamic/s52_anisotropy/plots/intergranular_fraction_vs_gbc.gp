# s52: share of broken bonds joining two grains
# Redraw with: gnuplot intergranular_fraction_vs_gbc.gp
if (strstrt(GPVAL_TERMINALS, 'pngcairo') > 0) {
  set terminal pngcairo size 960,640 noenhanced font 'Sans,11'
} else {
  set terminal png size 960,640 noenhanced
}
if (!exists('output_file')) output_file = 'intergranular_fraction_vs_gbc.png'
set output output_file
set title 's52: share of broken bonds joining two grains'
set xlabel 'microstructure.grain_boundary_coefficient'
set ylabel 'crack.intergranular_fraction'
set grid
set key below
set format y '%g'
set format x '%g'
set offsets graph 0.03, graph 0.03, graph 0.05, graph 0.05
plot 'intergranular_fraction_vs_gbc.dat' index 0 using 1:2 with linespoints lw 1.5 pt 7 ps 1.1 title 'scene.name = (a,b) 100 grains, [-45, 45]', \
     'intergranular_fraction_vs_gbc.dat' index 1 using 1:2 with linespoints lw 1.5 pt 7 ps 1.1 title 'scene.name = (c,d) 100 grains, [-10, 10]', \
     'intergranular_fraction_vs_gbc.dat' index 2 using 1:2 with linespoints lw 1.5 pt 7 ps 1.1 title 'scene.name = (e,f) 200 grains, [-45, 45]', \
     'intergranular_fraction_vs_gbc.dat' index 3 using 1:2 with linespoints lw 1.5 pt 7 ps 1.1 title 'scene.name = (g,h) 200 grains, [-10, 10]'
unset output
