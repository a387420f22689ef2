# s43: crack length at 3 us, BB against OSB
# Redraw with: gnuplot crack_length_vs_gbc.gp
if (strstrt(GPVAL_TERMINALS, 'pngcairo') > 0) {
  set terminal pngcairo size 960,640 noenhanced font 'Sans,11'
} else {
  set terminal png size 960,640 noenhanced
}
if (!exists('output_file')) output_file = 'crack_length_vs_gbc.png'
set output output_file
set title 's43: crack length at 3 us, BB against OSB'
set xlabel 'microstructure.grain_boundary_coefficient'
set ylabel 'crack.length'
set grid
set key below
set format y '%g'
set format x '%g'
set offsets graph 0.03, graph 0.03, graph 0.05, graph 0.05
plot 'crack_length_vs_gbc.dat' index 0 using 1:2 with linespoints lw 1.5 pt 7 ps 1.1 title 'material.type = osb_cubic', \
     'crack_length_vs_gbc.dat' index 1 using 1:2 with linespoints lw 1.5 pt 7 ps 1.1 title 'material.type = bb_cubic'
unset output
