# (a) crack initiation time (s) against orientation (deg), Fig. 20a
# Redraw with: gnuplot initiation_time.gp
if (strstrt(GPVAL_TERMINALS, 'pngcairo') > 0) {
  set terminal pngcairo size 960,640 noenhanced font 'Sans,11'
} else {
  set terminal png size 960,640 noenhanced
}
if (!exists('output_file')) output_file = 'initiation_time.png'
set output output_file
set title '(a) crack initiation time (s) against orientation (deg), Fig. 20a'
set xlabel 'material.orientation_deg'
set ylabel 'crack.initiation_time'
set grid
set key below
set format y '%g'
set format x '%g'
set offsets graph 0.03, graph 0.03, graph 0.05, graph 0.05
plot 'initiation_time.dat' index 0 using 1:2 with linespoints lw 1.5 pt 7 ps 1.1 title 'group = TRIG1.5', \
     'initiation_time.dat' index 1 using 1:2 with linespoints lw 1.5 pt 7 ps 1.1 title 'group = TRIG1', \
     'initiation_time.dat' index 2 using 1:2 with linespoints lw 1.5 pt 7 ps 1.1 title 'group = TRIG0.5', \
     'initiation_time.dat' index 3 using 1:2 with linespoints lw 1.5 pt 7 ps 1.1 title 'group = RECT1.5', \
     'initiation_time.dat' index 4 using 1:2 with linespoints lw 1.5 pt 7 ps 1.1 title 'group = RECT1', \
     'initiation_time.dat' index 5 using 1:2 with linespoints lw 1.5 pt 7 ps 1.1 title 'group = RECT0.5', \
     'initiation_time.dat' index 6 using 1:2 with linespoints lw 1.5 pt 7 ps 1.1 title 'group = CIR1.5', \
     'initiation_time.dat' index 7 using 1:2 with linespoints lw 1.5 pt 7 ps 1.1 title 'group = CIR1', \
     'initiation_time.dat' index 8 using 1:2 with linespoints lw 1.5 pt 7 ps 1.1 title 'group = CIR0.5'
unset output
