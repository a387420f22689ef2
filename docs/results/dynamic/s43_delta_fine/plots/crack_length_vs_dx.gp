# s43: crack length at 3 us against dx (m = 6)
# Redraw with: gnuplot crack_length_vs_dx.gp
if (strstrt(GPVAL_TERMINALS, 'pngcairo') > 0) {
  set terminal pngcairo size 960,640 noenhanced font 'Sans,11'
} else {
  set terminal png size 960,640 noenhanced
}
if (!exists('output_file')) output_file = 'crack_length_vs_dx.png'
set output output_file
set title 's43: crack length at 3 us against dx (m = 6)'
set xlabel 'lattice.spacing'
set ylabel 'crack.length'
set grid
set key below
set format y '%g'
set format x '%g'
set offsets graph 0.03, graph 0.03, graph 0.05, graph 0.05
plot 'crack_length_vs_dx.dat' index 0 using 1:2 with linespoints lw 1.5 pt 7 ps 1.1 title 'scene.name = energy, GBC 0.5', \
     'crack_length_vs_dx.dat' index 1 using 1:2 with linespoints lw 1.5 pt 7 ps 1.1 title 'scene.name = energy, GBC 1', \
     'crack_length_vs_dx.dat' index 2 using 1:2 with linespoints lw 1.5 pt 7 ps 1.1 title 'scene.name = energy, GBC 2', \
     'crack_length_vs_dx.dat' index 3 using 1:2 with linespoints lw 1.5 pt 7 ps 1.1 title 'scene.name = moment, GBC 0.5', \
     'crack_length_vs_dx.dat' index 4 using 1:2 with linespoints lw 1.5 pt 7 ps 1.1 title 'scene.name = moment, GBC 1', \
     'crack_length_vs_dx.dat' index 5 using 1:2 with linespoints lw 1.5 pt 7 ps 1.1 title 'scene.name = moment, GBC 2'
unset output
