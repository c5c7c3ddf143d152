<Map>
  <Line x1="4" y1="8" x2="6" y2="8" x1="9"/>
</Map>
