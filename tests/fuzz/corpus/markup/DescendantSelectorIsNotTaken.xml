<ui>
  <style selector="#bedroom .card-title" opacity="0.5"/>
  <column id="bedroom"><label class="card-title"/></column>
</ui>