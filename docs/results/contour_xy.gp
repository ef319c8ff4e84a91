set terminal pngcairo size 1000,620 noenhanced font 'Sans,10'
set output 'docs/results/contour_xy.png'
set title 'Contour in the x-y plane'
set xlabel 'x (mm)'
set ylabel 'y (mm)'
set grid xtics ytics mxtics mytics
set key outside right top
set datafile missing 'NaN'
set size ratio -1
plot 'docs/results/contour_xy.dat' index 0 using 1:2 with lines lw 1.5 title 'floater'
