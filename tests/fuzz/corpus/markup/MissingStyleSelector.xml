<ui>
  <style opacity="0.5"/>
</ui>