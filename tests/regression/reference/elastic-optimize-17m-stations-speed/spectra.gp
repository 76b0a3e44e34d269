set terminal pngcairo size 1000,600 font ',11'
set output 'spectra.png'
set datafile separator ','
set key autotitle columnhead
set grid
set title 'Equator deflection spectra after the start-up transient: optimize-17m-stations-speed'
set xlabel 'frequency [per revolution]'
set ylabel 'amplitude [mm]'
set logscale y
set xrange [0:8]
set xtics 1
plot 'spectra.csv' every ::1 u 3:($4*1000) w lp pt 7 ps 0.6 lw 1.5 title 'u (plunge)', '' every ::1 u 3:($5*1000) w lp pt 5 ps 0.6 lw 1.5 title 'v (chordwise)'
